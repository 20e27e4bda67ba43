<?xml version="1.0"?>
<!-- fdmkit test (tests/unit/jsbsim_initialize_v2_test.cpp): ECI position at an Earth position angle of
     90 deg, at rest in ECI, turning with the Earth. -->
<initialize name="reset_v2_eci" version="2.0">
  <earth_position_angle unit="DEG"> 90.0 </earth_position_angle>
  <position frame="ECI" unit="M">
    <x> 6378137.0 </x> <y> 0.0 </y> <z> 0.0 </z>
  </position>
  <orientation unit="DEG" frame="ECI">
    <roll> 0.0 </roll> <pitch> -90.0 </pitch> <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="ECI">
    <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="ECI">
    <x> 0.0 </x> <y> 0.0 </y> <z> 7.292115e-5 </z>
  </attitude_rate>
</initialize>
