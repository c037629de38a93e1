<edges><edge id="AB" from="A" to="B" numLanes="3" speed="25"/><edge id="BC" from="B" to="C" numLanes="3" speed="25"/><edge id="CD" from="C" to="D" numLanes="3" speed="25"/></edges>
