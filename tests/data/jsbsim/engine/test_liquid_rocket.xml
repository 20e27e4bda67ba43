<?xml version="1.0"?>
<!-- fdmkit's test liquid rocket (tests/unit/jsbsim_rocket_test.cpp): 10 lbs/s of fuel and 12 lbs/s
     of oxidiser at full throttle (mixture ratio 1.2), Isp 260 s, no combustion below 40 %. -->
<rocket_engine name="test liquid rocket">
  <isp> 260 </isp>
  <maxthrottle> 1.00 </maxthrottle>
  <minthrottle> 0.40 </minthrottle>
  <slfuelflowmax unit="LBS/SEC"> 10.0 </slfuelflowmax>
  <sloxiflowmax unit="LBS/SEC"> 12.0 </sloxiflowmax>
</rocket_engine>
