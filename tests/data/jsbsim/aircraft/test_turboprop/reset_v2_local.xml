<?xml version="1.0"?>
<!-- fdmkit test (tests/unit/jsbsim_initialize_v2_test.cpp): a radius, a local velocity, a local rate. -->
<initialize name="reset_v2_local" version="2.0">
  <position frame="ECEF">
    <longitude unit="DEG"> 0.0 </longitude>
    <latitude unit="DEG"> 0.0 </latitude>
    <radius unit="FT"> 20925646.3 </radius>
  </position>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x> 100.0 </x> <y> 0.0 </y> <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="LOCAL">
    <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z>
  </attitude_rate>
</initialize>
