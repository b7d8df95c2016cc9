<?xml version="1.0" encoding="UTF-8"?>
<!--
  Static check: the whole body as one rigid body standing on its six foot contacts.

  Every joint is locked: the six leg hinges at zero angle (the upright reference posture of
  docs/model.md) and the five lumbar disc levels fused, so only the free pelvis moves (6 DOF) and
  the only compliance left is the ground contact. No ligaments, no muscles. Expected: the sum of
  the vertical contact forces settles to m g = 68 kg * 9.80665 m/s^2 = 666.9 N, each contact
  sinking by a fraction of a millimetre (about 0.3 mm if all six share the load equally), the
  centre of mass stays above the support, and nothing moves horizontally. Settling is on so that
  t_SET is reported as well; the run ends at t = 1 s.
-->
<scenario name="static_check" description="All joints locked, free pelvis, standing on the contacts">
  <subject mass="68" height="1.78" sex="male"/>
  <discs variant="nonlinear" fused="true"/>                 <!-- every disc level welded -->
  <upper_body joint="weld"/>
  <pelvis mode="free"/>
  <masses set="full"/>
  <locks>
    <lock joint="all" angle_deg="0"/>                       <!-- hips, knees, ankles, both sides -->
  </locks>
  <ligaments enabled="false"/>
  <!-- v = 0.003 m/s (k/v = 1.3e8 N s/m^2): with App. 8's v = 1 m/s the rigid body rocks on its
       contacts at ~2.3 Hz with a damping ratio of ~0.002 and is still swinging by 2 % after 4 s.
       The static forces do not depend on the damping. -->
  <contact k="4e5" v="0.003" mu="0.8" v_slip="0.01" layout="heel-two-balls"/>   <!-- a tripod per foot -->
  <initial drop_height_mm="0" vz="0"/>
  <integrator type="cvode" accuracy="1e-4"/>   <!-- CVODE with the structured Jacobian; agreement with CPodes: test/validation/cvode_agreement_test.cpp -->
  <settle enabled="true" tolerance="0.05" hold="0.001" max_time="0.5"/>
  <stop time="1.0"/>
  <output interval="1e-3" sto="true" accelerations="false" ligaments="false" muscles="false"/>
</scenario>
