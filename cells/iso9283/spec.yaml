# Stated values of the manufacturer (UR10e data sheet: pose repeatability ±0.05 mm) and the
# title block of the report. Lengths in mm, angles in degrees, times in seconds.
cell: dual-arm-belt
robot: left (UR10e)
serial_number: UR10E-20265501
instrument: laser tracker, 0.015 mm + 6 µm/m (MPE)
conditions: rated load 12.5 kg, 100 % velocity, unidirectional approach
tester: A. Tester
witness: B. Witness
RP_mm: 0.05
AP_mm: 0.10
RPori_deg: 0.02
AD_mm: 0.05
RD_mm: 0.05
stabilization_band_mm: 0.05
stabilization_time_s: 0.5
overshoot_mm: 0.5
dAP_mm: 0.05
dRP_mm: 0.02
