<?xml version="1.0" encoding="UTF-8"?>
<!--
  Heel impact after a free fall (Rupp et al. 2015, Appendix 8, Fig. 14).

  The paper: "a double heel contact of the model with the ground after a free fall of about 8 mm,
  i.e. after about 0.04 s, starting from a completely symmetrical initial position". The ankles are
  bracket joints "fixed in a slightly dorsally flexed orientation" so that the ball contacts cannot
  interfere; the upper body is fixed to L1 ("L1-plus upper body"); the segment masses are the bony
  parts only (wobbling masses neglected, the pelvis 3.0 kg) and one third of the 36.8 kg upper body
  acts effectively (25.0 kg decelerated in all).

  Our choices where the paper gives no number:
  - Ankle angle: 4 deg of dorsiflexion. With the frame convention of docs/model.md a lock angle is a
    rotation of the child (the foot) about +y (the subject's left), which turns the toes down, so
    dorsiflexion is negative: angle_deg="-4". With a heel-to-ball distance of the order of 0.15 m
    this lifts the ball contacts about 10 mm above the heels, more than the ~2 mm heel deformation.
  - Hips and knees locked straight: the leg muscles are not modelled in this run, so nothing else
    would hold the legs during the 60 ms after touch-down.
  - Ligaments on (passive structures of the spine, as in the paper's full model); no muscles.
  - Accuracy 1e-6 and a 0.1 ms step limit: the contact builds up within a few milliseconds and
    the paper resolves acceleration peaks 0.01 ms apart; the step limit keeps the integrator from
    stepping over the touch-down at about 0.040 s after the smooth free fall. 1e-6, not 1e-5: with
    linear-M discs L5's acceleration has two maxima 0.1 % apart (44.3 and 45.8 ms), and at 1e-5
    the cvode integrator ranks them the other way round than at 1e-6 (both CPodes and cvode).
-->
<scenario name="impact"
          description="Appendix 8: free fall from 8 mm onto both heels, bony masses, ankles braced">
  <subject mass="68" height="1.78" sex="male"/>             <!-- the paper's reference subject -->
  <discs variant="nonlinear" damping="1.0"/>                 <!-- Eq. 1, F (1 + d v) with d = 1 -->
  <upper_body joint="weld" inertia="point" effective_mass_fraction="0.3333333333333333"/>
  <pelvis mode="free"/>
  <masses set="bony"/>                                       <!-- App. 8: skeleton only -->
  <locks>
    <lock joint="ankles" angle_deg="-4"/>                    <!-- dorsiflexed brackets (toes up) -->
    <lock joint="knees"/>                                    <!-- straight -->
    <lock joint="hips"/>
  </locks>
  <ligaments enabled="true"/>
  <contact k="4e5" v="1.0" mu="0.8" v_slip="0.01" layout="heel-ball-toe"/>   <!-- App. 8: k = 4e5 N/m, k/v = 4e5 N s/m^2; heel, ball, toe -->
  <initial drop_height_mm="8" vz="0" spine_equilibrium="internal"/>  <!-- heels 8 mm up, at rest; spine balanced against the ligament pre-tension -->
  <integrator type="cvode" accuracy="1e-6" max_step="1e-4"/>   <!-- agreement with CPodes: test/validation/cvode_agreement_test.cpp -->
  <settle enabled="false"/>                                  <!-- the fall starts at t = 0 -->
  <stop time="0.1"/>                                         <!-- touch-down ~0.040 s, Fig. 14 ends at 0.07 s -->
  <output interval="1e-4" sto="true" accelerations="true" ligaments="true" muscles="false"/>
</scenario>
