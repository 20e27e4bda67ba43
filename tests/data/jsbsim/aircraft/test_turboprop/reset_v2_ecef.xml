<?xml version="1.0"?>
<!-- fdmkit test (tests/unit/jsbsim_initialize_v2_test.cpp): ECEF position, orientation, velocity and rate. -->
<initialize name="reset_v2_ecef" version="2.0">
  <position frame="ECEF" unit="M">
    <x> 6378441.8 </x> <y> 0.0 </y> <z> 0.0 </z>
  </position>
  <orientation unit="DEG" frame="ECEF">
    <roll> 0.0 </roll> <pitch> -90.0 </pitch> <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="ECEF">
    <x> 0.0 </x> <y> 100.0 </y> <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="ECEF">
    <x> 0.0 </x> <y> 0.0 </y> <z> 0.01 </z>
  </attitude_rate>
</initialize>
