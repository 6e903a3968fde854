<!--
  Unitree G1 (rev_1_0), 21 actuated DoF, written for humanoid_gym from the published inertial and
  kinematic numbers of the SkillBlender training asset g1_29dof_lock_waist_rev_1_0_modified.urdf
  (SkillBlender commit 63d43fc, 33.3411 kg); see ../shared/reference/robots_g1.md and robots.md in the
  project history. Primitive geoms only, no meshes.

  Locked / merged (SkillBlender's 21-DoF configuration of the 29-DoF robot):
    waist_roll_joint, waist_pitch_joint locked at 0: waist_roll_link, torso_link, head_link and
      logo_link are merged into "waist_yaw_link" (8.117 kg); the torso_link frame is the site "torso";
    the 6 wrist joints and the rubber-hand palm joints locked at 0: wrist roll/pitch/yaw links and the
      rubber hand are merged into each "*_elbow_link" (1.42407 kg); the rubber_hand frame is the
      end-effector site "*_wrist";
    pelvis_contour_link (0.001 kg) merged into the pelvis; IMUs, d435 and mid360 kept as sites.
  Joint armature = the reflected rotor inertias of the G1 motor classes (mjlab / Menagerie-MJX);
  SkillBlender itself trains with armature 0.

  Conventions shared by every robot of the project (the env finds everything by name):
    root body "pelvis" with the free joint "floating_base";
    one <position> actuator per hinge, named like its joint, kp / kv = the reference PD gains,
    forcerange = 0.85 x the URDF effort (the reference torque clip);
    sites "left_wrist", "right_wrist" (end effectors), "left_foot", "right_foot" (foot-body origins),
    "torso" (torso-link origin) and "imu" (imu_in_pelvis; "imu_torso" is the second IMU).
  Geom classes: "collision" (contacts, no mass: <inertial> alone sets the dynamics) and "visual"
  (no contacts, no mass). Foot soles (box bottoms) at z = -0.035 in the ankle_roll frame,
  footprint x [-0.055, 0.125], y +-0.035, like the SkillBlender sole spheres.
-->
<mujoco model="g1">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.01" damping="0" frictionloss="0"/>
    <geom density="0" mass="0"/>
    <position forcelimited="true" ctrllimited="false"/>
    <default class="collision">
      <geom group="3" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.6 0.6 0.65 1"/>
      <default class="foot">
        <geom rgba="0.2 0.2 0.2 1" priority="1" friction="1 0.005 0.0001"/>
      </default>
    </default>
    <default class="visual">
      <geom group="2" contype="0" conaffinity="0" rgba="0.75 0.75 0.8 1"/>
    </default>
    <site group="4" size="0.01" rgba="1 0.2 0.2 1"/>
  </default>

  <worldbody>
    <body name="pelvis" pos="0 0 0.8">
      <freejoint name="floating_base"/>
      <inertial pos="0 0 -0.0760301" mass="3.814"
                fullinertia="0.010555 0.0093148 0.0079185 0 2.1e-6 0"/>
      <geom class="collision" type="sphere" size="0.07" pos="0 0 -0.08"/>
      <site name="imu" pos="0.04525 0 -0.08339"/>

      <!-- left leg -->
      <body name="left_hip_pitch_link" pos="0 0.064452 -0.1027">
        <joint name="left_hip_pitch_joint" axis="0 1 0" range="-2.5307 2.8798" armature="0.010178"/>
        <inertial pos="0.002741 0.047791 -0.02606" mass="1.35"
                  fullinertia="0.001811 0.0014193 0.0012812 3.68e-5 -3.44e-5 0.000171"/>
        <geom class="visual" type="cylinder" size="0.04 0.04" pos="0 0.05 -0.02" quat="0.7071068 0.7071068 0 0"/>
        <body name="left_hip_roll_link" pos="0 0.052 -0.030465" quat="0.996179 0 -0.0873386 0">
          <joint name="left_hip_roll_joint" axis="1 0 0" range="-0.5236 2.9671" armature="0.025102"/>
          <inertial pos="0.029812 -0.001045 -0.087934" mass="1.52"
                    fullinertia="0.0023773 0.0024123 0.0016595 -3.8e-6 -0.0003908 1.84e-5"/>
          <geom class="visual" type="box" size="0.05 0.045 0.07" pos="0.027 0 -0.05"/>
          <body name="left_hip_yaw_link" pos="0.025001 0 -0.12412">
            <joint name="left_hip_yaw_joint" axis="0 0 1" range="-2.7576 2.7576" armature="0.010178"/>
            <inertial pos="-0.057709 -0.010981 -0.15078" mass="1.702"
                      fullinertia="0.0057774 0.0076124 0.003149 -0.0005411 -0.0023948 -0.0007072"/>
            <geom class="collision" type="capsule" size="0.045 0.075" pos="-0.025 0 -0.1" quat="0.96639 0 0.257081 0"/>
            <body name="left_knee_link" pos="-0.078273 0.0021489 -0.17734" quat="0.996179 0 0.0873386 0">
              <joint name="left_knee_joint" axis="0 1 0" range="-0.087267 2.8798" armature="0.025102"/>
              <inertial pos="0.005457 0.003964 -0.12074" mass="1.932"
                        fullinertia="0.011329 0.011277 0.0015168 4.82e-5 -4.49e-5 -0.0007146"/>
              <geom class="collision" type="capsule" size="0.04 0.09" pos="0.007 0.005 -0.12"/>
              <body name="left_ankle_pitch_link" pos="0 -9.4445e-5 -0.30001">
                <joint name="left_ankle_pitch_joint" axis="0 1 0" range="-0.87267 0.5236" armature="0.007219"/>
                <inertial pos="-0.007269 0 0.011137" mass="0.074"
                          fullinertia="8.4e-6 1.89e-5 1.26e-5 0 -2.9e-6 0"/>
                <geom class="visual" type="sphere" size="0.018" pos="-0.006 0 0"/>
                <body name="left_ankle_roll_link" pos="0 0 -0.017558">
                  <joint name="left_ankle_roll_joint" axis="1 0 0" range="-0.2618 0.2618" armature="0.007219"/>
                  <inertial pos="0.026505 0 -0.016425" mass="0.608"
                            fullinertia="0.0002231 0.0016161 0.0016667 2e-7 8.91e-5 -1e-7"/>
                  <!-- sole at z = -0.035, footprint x [-0.055, 0.125], y +-0.035 (SkillBlender sole spheres) -->
                  <geom class="foot" type="box" size="0.09 0.035 0.01" pos="0.035 0 -0.025"/>
                  <site name="left_foot" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg -->
      <body name="right_hip_pitch_link" pos="0 -0.064452 -0.1027">
        <joint name="right_hip_pitch_joint" axis="0 1 0" range="-2.5307 2.8798" armature="0.010178"/>
        <inertial pos="0.002741 -0.047791 -0.02606" mass="1.35"
                  fullinertia="0.001811 0.0014193 0.0012812 -3.68e-5 -3.44e-5 -0.000171"/>
        <geom class="visual" type="cylinder" size="0.04 0.04" pos="0 -0.05 -0.02" quat="0.7071068 0.7071068 0 0"/>
        <body name="right_hip_roll_link" pos="0 -0.052 -0.030465" quat="0.996179 0 -0.0873386 0">
          <joint name="right_hip_roll_joint" axis="1 0 0" range="-2.9671 0.5236" armature="0.025102"/>
          <inertial pos="0.029812 0.001045 -0.087934" mass="1.52"
                    fullinertia="0.0023773 0.0024123 0.0016595 3.8e-6 -0.0003908 -1.84e-5"/>
          <geom class="visual" type="box" size="0.05 0.045 0.07" pos="0.027 0 -0.05"/>
          <body name="right_hip_yaw_link" pos="0.025001 0 -0.12412">
            <joint name="right_hip_yaw_joint" axis="0 0 1" range="-2.7576 2.7576" armature="0.010178"/>
            <inertial pos="-0.057709 0.010981 -0.15078" mass="1.702"
                      fullinertia="0.0057774 0.0076124 0.003149 0.0005411 -0.0023948 0.0007072"/>
            <geom class="collision" type="capsule" size="0.045 0.075" pos="-0.025 0 -0.1" quat="0.96639 0 0.257081 0"/>
            <body name="right_knee_link" pos="-0.078273 -0.0021489 -0.17734" quat="0.996179 0 0.0873386 0">
              <joint name="right_knee_joint" axis="0 1 0" range="-0.087267 2.8798" armature="0.025102"/>
              <inertial pos="0.005457 -0.003964 -0.12074" mass="1.932"
                        fullinertia="0.011329 0.011277 0.0015168 -4.82e-5 4.49e-5 0.0007146"/>
              <geom class="collision" type="capsule" size="0.04 0.09" pos="0.007 -0.005 -0.12"/>
              <body name="right_ankle_pitch_link" pos="0 9.4445e-5 -0.30001">
                <joint name="right_ankle_pitch_joint" axis="0 1 0" range="-0.87267 0.5236" armature="0.007219"/>
                <inertial pos="-0.007269 0 0.011137" mass="0.074"
                          fullinertia="8.4e-6 1.89e-5 1.26e-5 0 -2.9e-6 0"/>
                <geom class="visual" type="sphere" size="0.018" pos="-0.006 0 0"/>
                <body name="right_ankle_roll_link" pos="0 0 -0.017558">
                  <joint name="right_ankle_roll_joint" axis="1 0 0" range="-0.2618 0.2618" armature="0.007219"/>
                  <inertial pos="0.026505 0 -0.016425" mass="0.608"
                            fullinertia="0.0002231 0.0016161 0.0016667 -2e-7 8.91e-5 1e-7"/>
                  <geom class="foot" type="box" size="0.09 0.035 0.01" pos="0.035 0 -0.025"/>
                  <site name="right_foot" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- waist (roll/pitch locked; torso, head, logo merged) and arms -->
      <body name="waist_yaw_link" pos="0 0 0">
        <joint name="waist_yaw_joint" axis="0 0 1" range="-2.618 2.618" armature="0.010178"/>
        <inertial pos="-0.00181063 0.000333557 0.22109" mass="8.117"
                  fullinertia="0.13372 0.12185 0.027699 3.3876e-5 -0.0035456 -2.5092e-5"/>
        <geom class="collision" type="box" size="0.07 0.095 0.16" pos="0.004 0 0.2"/>
        <geom class="collision" type="sphere" size="0.06" pos="-0.0039635 0 0.474"/>
        <geom class="visual" type="cylinder" size="0.042 0.027" pos="0 0 0.027"/>
        <site name="torso" pos="-0.0039635 0 0.044"/>
        <site name="imu_torso" pos="-0.0435535 -0.00224 0.19192"/>
        <site name="d435" pos="0.05366 0.01753 0.47387" quat="0.91496 0 0.403545 0"/>
        <site name="mid360" pos="-0.00368 3e-5 0.46018" quat="0.999799 0 0.0200699 0"/>

        <body name="left_shoulder_pitch_link" pos="-7.2e-6 0.10022 0.29178" quat="0.990264 0.139201 1.38722e-5 -9.86868e-5">
          <joint name="left_shoulder_pitch_joint" axis="0 1 0" range="-3.0892 2.6704" armature="0.00361"/>
          <inertial pos="0 0.035892 -0.011628" mass="0.718"
                    fullinertia="0.0004291 0.000453 0.000423 -9.2e-6 6.4e-6 2.26e-5"/>
          <geom class="visual" type="cylinder" size="0.03 0.035" pos="0 0.037 -0.005" quat="0.7071068 0.7071068 0 0"/>
          <body name="left_shoulder_roll_link" pos="0 0.038 -0.013831" quat="0.990268 -0.139172 0 0">
            <joint name="left_shoulder_roll_joint" axis="1 0 0" range="-1.5882 2.2515" armature="0.00361"/>
            <inertial pos="-0.000227 0.00727 -0.063243" mass="0.643"
                      fullinertia="0.0006177 0.0006912 0.0003894 -1e-6 8.7e-6 -5.3e-6"/>
            <geom class="collision" type="capsule" size="0.035 0.02" pos="-0.004 0.006 -0.053"/>
            <body name="left_shoulder_yaw_link" pos="0 0.00624 -0.1032">
              <joint name="left_shoulder_yaw_joint" axis="0 0 1" range="-2.618 2.618" armature="0.00361"/>
              <inertial pos="0.010773 -0.002949 -0.072009" mass="0.734"
                        fullinertia="0.0009988 0.0010605 0.0004354 7.9e-6 0.0001412 -2.86e-5"/>
              <geom class="collision" type="capsule" size="0.035 0.04" pos="0 0 -0.05"/>
              <body name="left_elbow_link" pos="0.015783 0 -0.080518">
                <joint name="left_elbow_joint" axis="0 1 0" range="-1.0472 2.0944" armature="0.00361"/>
                <inertial pos="0.134675 0.00265598 -0.0101165" mass="1.42407"
                          fullinertia="0.00065856 0.0084795 0.0084211 0.00020286 -1.127e-5 -1.7261e-6"/>
                <!-- forearm + locked wrist + rubber hand, x [0.02, 0.36] -->
                <geom class="collision" type="capsule" size="0.03 0.14" pos="0.19 0.002 -0.01" quat="0.7071068 0 0.7071068 0"/>
                <site name="left_wrist" pos="0.2255 0.00488791 -0.01"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_shoulder_pitch_link" pos="-7.2e-6 -0.10021 0.29178" quat="0.990264 -0.139201 1.38722e-5 9.86868e-5">
          <joint name="right_shoulder_pitch_joint" axis="0 1 0" range="-3.0892 2.6704" armature="0.00361"/>
          <inertial pos="0 -0.035892 -0.011628" mass="0.718"
                    fullinertia="0.0004291 0.000453 0.000423 9.2e-6 6.4e-6 -2.26e-5"/>
          <geom class="visual" type="cylinder" size="0.03 0.035" pos="0 -0.037 -0.005" quat="0.7071068 0.7071068 0 0"/>
          <body name="right_shoulder_roll_link" pos="0 -0.038 -0.013831" quat="0.990268 0.139172 0 0">
            <joint name="right_shoulder_roll_joint" axis="1 0 0" range="-2.2515 1.5882" armature="0.00361"/>
            <inertial pos="-0.000227 -0.00727 -0.063243" mass="0.643"
                      fullinertia="0.0006177 0.0006912 0.0003894 1e-6 8.7e-6 5.3e-6"/>
            <geom class="collision" type="capsule" size="0.035 0.02" pos="-0.004 -0.006 -0.053"/>
            <body name="right_shoulder_yaw_link" pos="0 -0.00624 -0.1032">
              <joint name="right_shoulder_yaw_joint" axis="0 0 1" range="-2.618 2.618" armature="0.00361"/>
              <inertial pos="0.010773 0.002949 -0.072009" mass="0.734"
                        fullinertia="0.0009988 0.0010605 0.0004354 -7.9e-6 0.0001412 2.86e-5"/>
              <geom class="collision" type="capsule" size="0.035 0.04" pos="0 0 -0.05"/>
              <body name="right_elbow_link" pos="0.015783 0 -0.080518">
                <joint name="right_elbow_joint" axis="0 1 0" range="-1.0472 2.0944" armature="0.00361"/>
                <inertial pos="0.134675 -0.00265598 -0.0101165" mass="1.42407"
                          fullinertia="0.00065856 0.0084795 0.0084211 -0.00020286 -1.127e-5 1.7261e-6"/>
                <geom class="collision" type="capsule" size="0.03 0.14" pos="0.19 -0.002 -0.01" quat="0.7071068 0 0.7071068 0"/>
                <site name="right_wrist" pos="0.2255 -0.00488791 -0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="left_hip_pitch_joint" joint="left_hip_pitch_joint" kp="200" kv="5" forcerange="-74.8 74.8"/>
    <position name="left_hip_roll_joint" joint="left_hip_roll_joint" kp="150" kv="5" forcerange="-118.15 118.15"/>
    <position name="left_hip_yaw_joint" joint="left_hip_yaw_joint" kp="150" kv="5" forcerange="-74.8 74.8"/>
    <position name="left_knee_joint" joint="left_knee_joint" kp="200" kv="5" forcerange="-118.15 118.15"/>
    <position name="left_ankle_pitch_joint" joint="left_ankle_pitch_joint" kp="20" kv="4" forcerange="-42.5 42.5"/>
    <position name="left_ankle_roll_joint" joint="left_ankle_roll_joint" kp="20" kv="4" forcerange="-42.5 42.5"/>
    <position name="right_hip_pitch_joint" joint="right_hip_pitch_joint" kp="200" kv="5" forcerange="-74.8 74.8"/>
    <position name="right_hip_roll_joint" joint="right_hip_roll_joint" kp="150" kv="5" forcerange="-118.15 118.15"/>
    <position name="right_hip_yaw_joint" joint="right_hip_yaw_joint" kp="150" kv="5" forcerange="-74.8 74.8"/>
    <position name="right_knee_joint" joint="right_knee_joint" kp="200" kv="5" forcerange="-118.15 118.15"/>
    <position name="right_ankle_pitch_joint" joint="right_ankle_pitch_joint" kp="20" kv="4" forcerange="-42.5 42.5"/>
    <position name="right_ankle_roll_joint" joint="right_ankle_roll_joint" kp="20" kv="4" forcerange="-42.5 42.5"/>
    <position name="waist_yaw_joint" joint="waist_yaw_joint" kp="200" kv="5" forcerange="-74.8 74.8"/>
    <position name="left_shoulder_pitch_joint" joint="left_shoulder_pitch_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="left_shoulder_roll_joint" joint="left_shoulder_roll_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="left_shoulder_yaw_joint" joint="left_shoulder_yaw_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="left_elbow_joint" joint="left_elbow_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="right_shoulder_pitch_joint" joint="right_shoulder_pitch_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="right_shoulder_roll_joint" joint="right_shoulder_roll_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="right_shoulder_yaw_joint" joint="right_shoulder_yaw_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
    <position name="right_elbow_joint" joint="right_elbow_joint" kp="40" kv="10" forcerange="-21.25 21.25"/>
  </actuator>
</mujoco>
