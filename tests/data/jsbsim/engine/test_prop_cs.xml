<?xml version="1.0"?>
<!-- A constant-speed propeller: C_P grows linearly with the blade angle (0.01 at 10 deg, 0.11 at
     40 deg) at every advance ratio; the governor holds 1200 + 800 * advance propeller RPM. -->
<propeller name="test constant-speed propeller">
  <ixx unit="SLUG*FT2"> 10 </ixx>
  <diameter unit="FT"> 10 </diameter>
  <numblades> 3 </numblades>
  <gearratio> 2 </gearratio>
  <minpitch> 10 </minpitch>
  <maxpitch> 40 </maxpitch>
  <minrpm> 1200 </minrpm>
  <maxrpm> 2000 </maxrpm>
  <table name="C_THRUST" type="internal"> <tableData>
            10     40
      0.0  0.02   0.12
      3.0  0.02   0.12 </tableData> </table>
  <table name="C_POWER" type="internal"> <tableData>
            10     40
      0.0  0.01   0.11
      3.0  0.01   0.11 </tableData> </table>
</propeller>
