<?xml version="1.0"?>
<nozzle name="test nozzle"> <area unit="FT2"> 0.1 </area> </nozzle>
