<?xml version="1.0"?>
<!-- fdmkit's test solid motor (tests/unit/jsbsim_rocket_test.cpp): 1000 lbs of vacuum thrust until
     100 lbs of propellant are burnt, Isp 250 s, a 0.25 s sine build-up. The commas are as in
     JSBSim's Estes_E9.xml. -->
<rocket_engine name="test solid motor">
  <isp> 250 </isp>
  <builduptime> 0.25 </builduptime>
  <thrust_table name="propulsion/thrust_prop_remain" type="internal">
    <tableData>
        0.0,  1000.0
      100.0,  1000.0
      101.0,     0.0
    </tableData>
  </thrust_table>
</rocket_engine>
