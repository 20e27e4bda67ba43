<?xml version="1.0"?>
<!-- fdmkit test aircraft: the solid motor on 100 lbs of propellant, exhausting through a 0.1 ft2 nozzle (tests/unit/jsbsim_rocket_test.cpp) -->
<fdm_config name="test_solid_rocket" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 20 </wingspan> <chord unit="FT"> 5 </chord>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 100 </ixx> <iyy unit="SLUG*FT2"> 200 </iyy> <izz unit="SLUG*FT2"> 250 </izz>
    <emptywt unit="LBS"> 1000 </emptywt>
    <location name="CG" unit="IN"> <x> 24 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <propulsion>
    <tank type="FUEL"> <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
      <capacity unit="LBS"> 100 </capacity> <contents unit="LBS"> 100 </contents> <priority> 1 </priority> </tank>
    <engine file="test_solid_motor"> <feed> 0 </feed> 
      <thruster file="test_nozzle"> <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location> </thruster>
    </engine>
  </propulsion>
</fdm_config>
