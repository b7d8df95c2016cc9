<?xml version="1.0" encoding="UTF-8"?>
<!--
  Quiet stance (issue: legs that stand). The full model (discs, ligaments, 124 trunk and 70 leg
  muscles) starts upright in static spinal equilibrium on preloaded contacts, settles (t_SET as in
  the flexion experiment, §2.6) and then stands for 5 s under λ stance control of the legs, with
  the stance stimulation of the trunk (abdominal 0.05, back 0.05). Same controller settings as
  data/scenarios/flexion.xml; the choices are documented there and in docs/model.md.
-->
<scenario name="stance" description="Full model settles and stands quietly until t = 5 s">
  <subject mass="68" height="1.78" sex="male"/>
  <discs variant="nonlinear" damping="1.0"/>
  <upper_body joint="weld" inertia="point"/>
  <pelvis mode="free"/>
  <masses set="full"/>
  <joint_limits enabled="true"/>
  <ligaments enabled="true"/>
  <muscles trunk="true" legs="true" parameter_set="A" activation="first-order">
    <stim target="abdominal" value="0.05"/>
    <stim target="back" value="0.05"/>
    <stim target="legs" value="0.05"/>
    <lambda kp="10" kd="0.5" delay="0" offset="0" signal="mtc"/>
  </muscles>
  <contact k="4e5" v="1.0" mu="0.8" v_slip="0.01" layout="heel-ball-toe"/>   <!-- heel, ball, toe (docs/model.md) -->
  <initial drop_height_mm="0" spine_equilibrium="gravity" contact_preload="true"/>
  <integrator type="cvode" accuracy="1e-4"/>   <!-- CVODE with the structured Jacobian; agreement with CPodes: test/validation/cvode_agreement_test.cpp -->
  <settle enabled="true" tolerance="0.05" hold="0.001" max_time="2"/>
  <stop time="5"/>                                          <!-- absolute time, settling included -->
  <output interval="1e-3" sto="true" ligaments="false" muscles="false"/>
</scenario>
