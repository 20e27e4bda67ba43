<?xml version="1.0"?>
<!-- fdmkit test (tests/unit/jsbsim_initialize_v2_test.cpp): a version-2 file with a geodetic position. -->
<initialize name="reset_v2_lla" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 30.0 </latitude>
    <longitude unit="DEG"> -90.0 </longitude>
    <altitudeMSL unit="FT"> 1000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll> <pitch> 5.0 </pitch> <yaw> 90.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="BODY">
    <x> 200.0 </x> <y> 0.0 </y> <z> 10.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">
    <roll> 0.01 </roll> <pitch> 0.02 </pitch> <yaw> 0.03 </yaw>
  </attitude_rate>
  <running> 0 </running>
</initialize>
