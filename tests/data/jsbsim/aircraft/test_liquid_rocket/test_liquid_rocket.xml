<?xml version="1.0"?>
<!-- fdmkit test aircraft: the liquid rocket fed from a 100 lbs fuel and a 150 lbs oxidiser tank (tests/unit/jsbsim_rocket_test.cpp) -->
<fdm_config name="test_liquid_rocket" version="2.0" release="ALPHA">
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
    <tank type="OXIDIZER"> <location unit="IN"> <x> 120 </x> <y> 0 </y> <z> 0 </z> </location>
      <capacity unit="LBS"> 150 </capacity> <contents unit="LBS"> 150 </contents> <priority> 1 </priority> </tank>
    <engine file="test_liquid_rocket"> <feed> 0 </feed> <feed> 1 </feed> 
      <thruster file="test_direct"> <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location> </thruster>
    </engine>
  </propulsion>
</fdm_config>
