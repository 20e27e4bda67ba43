<?xml version="1.0"?>
<!-- A fixed-pitch propeller with constant coefficients (C_P 0.05, C_T 0.08 at every advance ratio). -->
<propeller name="test fixed propeller">
  <ixx unit="SLUG*FT2"> 10 </ixx>
  <diameter unit="FT"> 6 </diameter>
  <numblades> 3 </numblades>
  <gearratio> 1 </gearratio>
  <table name="C_THRUST" type="internal"> <tableData> 0.0 0.08
    3.0 0.08 </tableData> </table>
  <table name="C_POWER" type="internal"> <tableData> 0.0 0.05
    3.0 0.05 </tableData> </table>
</propeller>
