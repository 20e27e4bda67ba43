<?xml version="1.0"?>
<!-- fdmkit's test turbine (tests/unit/jsbsim_turboprop_test.cpp): flat tables, idle 5 % and military
     100 % of its 10000 lbs everywhere; on a propeller JSBSim takes that thrust as ft lbs/s of power. -->
<turbine_engine name="test turbine">
  <milthrust> 10000.0 </milthrust>
  <bypassratio> 1.0 </bypassratio>
  <tsfc> 0.8 </tsfc>
  <idlen1> 30.0 </idlen1>
  <idlen2> 60.0 </idlen2>
  <function name="IdleThrust"> <value> 0.05 </value> </function>
  <function name="MilThrust"> <value> 1.0 </value> </function>
</turbine_engine>
