<nodes><node id="A" x="0" y="0"/><node id="B" x="600" y="0"/><node id="C" x="1200" y="0"/><node id="D" x="1500" y="0"/></nodes>
