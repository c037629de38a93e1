<routes><vType id="car" vClass="passenger"/><flow id="f" type="car" begin="0" end="300" period="exp(1.2)" from="AB" to="CD" departLane="random" departSpeed="max"/></routes>
