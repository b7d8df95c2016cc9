<?xml version="1.0" encoding="UTF-8"?>
<!--
  A 4-case study that takes seconds: the rigid static check (data/scenarios/static_check.xml) for
  0.2 s, body mass 60 or 80 kg times contact stiffness 3e5 or 5e5 N/m. Its weight_N must be
  m * 9.80665 m/s^2. scripts/ci_slurm.sh runs it locally (2 processes) and through a one-node Slurm
  and requires the same results.csv.
-->
<study name="four_cases" base="../../../data/scenarios/static_check.xml"
       description="2 x 2 grid on the static check: mass and contact stiffness">
  <set path="stop@time" value="0.2"/>
  <set path="output@sto" value="false"/>
  <parameter name="mass" path="subject@mass" min="60" max="80"/>
  <parameter name="k" path="contact@k" min="3e5" max="5e5"/>
  <design type="grid" levels="2"/>
  <output key="results.weight_N"/>
  <output key="results.grf_peak_N"/>
  <output key="t_set_s"/>
  <output key="end_reason"/>
</study>
