<!--
  Unitree H1, 19 actuated DoF, written for humanoid_gym from the published inertial and kinematic
  numbers of the SkillBlender training asset (h1_wrist.urdf, 51.6499 kg); see
  ../shared/reference/robots_h1.md in the project history. Primitive geoms only.

  Conventions shared by every robot of the project (the env finds everything by name):
    root body "pelvis" with the free joint "floating_base";
    one <position> actuator per hinge, named like its joint, kp / kv = the reference PD gains,
    forcerange = 0.85 x the URDF effort (the reference torque clip);
    sites "left_wrist", "right_wrist" (end effectors), "left_foot", "right_foot" (foot-body origins),
    "torso" (torso-body origin) and "imu".
  Geom classes: "collision" (contacts, no mass: <inertial> alone sets the dynamics) and "visual"
  (no contacts, no mass).
-->
<mujoco model="h1">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.1" damping="0" frictionloss="0"/>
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
    <body name="pelvis" pos="0 0 1.0">
      <freejoint name="floating_base"/>
      <inertial pos="-0.0002 4e-5 -0.04522" mass="5.39"
                fullinertia="0.044582 0.0082464 0.049021 8.7034e-5 -1.9893e-5 4.021e-6"/>
      <geom class="collision" type="box" size="0.06 0.1 0.04" pos="0 0 -0.045"/>

      <!-- left leg -->
      <body name="left_hip_yaw_link" pos="0 0.0875 -0.1742">
        <joint name="left_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="-0.04923 0.0001 0.0072" mass="2.244"
                  fullinertia="0.0025731 0.0030444 0.0022883 9.159e-6 -0.00051948 1.949e-6"/>
        <geom class="visual" type="cylinder" size="0.055 0.035" pos="-0.05 0 0" quat="0.7071068 0 0.7071068 0"/>
        <body name="left_hip_roll_link" pos="0.039468 0 0">
          <joint name="left_hip_roll_joint" axis="1 0 0" range="-0.43 0.43"/>
          <inertial pos="-0.0058 -0.00319 -9e-5" mass="2.232"
                    fullinertia="0.0020603 0.0022482 0.0024323 3.2115e-5 2.878e-6 -7.813e-6"/>
          <geom class="collision" type="box" size="0.05 0.06 0.05" pos="0 0.01 0"/>
          <body name="left_hip_pitch_link" pos="0 0.11536 0">
            <joint name="left_hip_pitch_joint" axis="0 1 0" range="-1.57 1.57"/>
            <inertial pos="0.00746 -0.02346 -0.08193" mass="4.152"
                      fullinertia="0.082618 0.081579 0.0060081 -0.00066654 0.0040725 0.0072024"/>
            <geom class="collision" type="box" size="0.03 0.025 0.22" pos="0.03 0 -0.16"/>
            <body name="left_knee_link" pos="0 0 -0.4">
              <joint name="left_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="-0.00136 -0.00512 -0.1384" mass="1.721"
                        fullinertia="0.012205 0.012509 0.0020629 -6.8431e-5 0.0010862 0.00022549"/>
              <geom class="collision" type="box" size="0.025 0.025 0.18" pos="0.025 0 -0.18"/>
              <body name="left_ankle_link" pos="0 0 -0.4">
                <joint name="left_ankle_joint" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0.048568 0 -0.045609" mass="0.552448"
                          fullinertia="0.000156 0.00362 0.003551 0 0.000143 0"/>
                <!-- sole at z = -0.070 like the training mesh; 8 cm wide like the visual foot -->
                <geom class="foot" type="box" size="0.12 0.04 0.01" pos="0.055 0 -0.06"/>
                <site name="left_foot" pos="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg -->
      <body name="right_hip_yaw_link" pos="0 -0.0875 -0.1742">
        <joint name="right_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="-0.04923 -0.0001 0.0072" mass="2.244"
                  fullinertia="0.0025731 0.0030444 0.0022883 -9.159e-6 -0.00051948 -1.949e-6"/>
        <geom class="visual" type="cylinder" size="0.055 0.035" pos="-0.05 0 0" quat="0.7071068 0 0.7071068 0"/>
        <body name="right_hip_roll_link" pos="0.039468 0 0">
          <joint name="right_hip_roll_joint" axis="1 0 0" range="-0.43 0.43"/>
          <inertial pos="-0.0058 0.00319 -9e-5" mass="2.232"
                    fullinertia="0.0020603 0.0022482 0.0024323 -3.2115e-5 2.878e-6 7.813e-6"/>
          <geom class="collision" type="box" size="0.05 0.06 0.05" pos="0 -0.01 0"/>
          <body name="right_hip_pitch_link" pos="0 -0.11536 0">
            <joint name="right_hip_pitch_joint" axis="0 1 0" range="-1.57 1.57"/>
            <inertial pos="0.00746 0.02346 -0.08193" mass="4.152"
                      fullinertia="0.082618 0.081579 0.0060081 0.00066654 0.0040725 -0.0072024"/>
            <geom class="collision" type="box" size="0.03 0.025 0.22" pos="0.03 0 -0.16"/>
            <body name="right_knee_link" pos="0 0 -0.4">
              <joint name="right_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="-0.00136 0.00512 -0.1384" mass="1.721"
                        fullinertia="0.012205 0.012509 0.0020629 6.8431e-5 0.0010862 -0.00022549"/>
              <geom class="collision" type="box" size="0.025 0.025 0.18" pos="0.025 0 -0.18"/>
              <body name="right_ankle_link" pos="0 0 -0.4">
                <joint name="right_ankle_joint" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0.048568 0 -0.045609" mass="0.552448"
                          fullinertia="0.000156 0.00362 0.003551 0 0.000143 0"/>
                <geom class="foot" type="box" size="0.12 0.04 0.01" pos="0.055 0 -0.06"/>
                <site name="right_foot" pos="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- torso and arms -->
      <body name="torso_link" pos="0 0 0">
        <joint name="torso_joint" axis="0 0 1" range="-2.35 2.35"/>
        <inertial pos="0.000489 0.002797 0.20484" mass="17.789"
                  fullinertia="0.4873 0.40963 0.12785 -0.00053763 0.0020276 -0.00074582"/>
        <geom class="collision" type="box" size="0.07 0.1 0.225" pos="0 0 0.245"/>
        <geom class="visual" type="sphere" size="0.073" pos="0.045 0 0.68"/>
        <site name="torso" pos="0 0 0"/>
        <site name="imu" pos="-0.04452 -0.01891 0.27756"/>

        <body name="left_shoulder_pitch_link" pos="0.0055 0.15535 0.42999" quat="0.976296 0.216438 0 0">
          <joint name="left_shoulder_pitch_joint" axis="0 1 0" range="-2.87 2.87"/>
          <inertial pos="0.005045 0.053657 -0.015715" mass="1.033"
                    fullinertia="0.0012985 0.00087279 0.00097338 -1.7333e-5 8.683e-6 3.9656e-5"/>
          <geom class="visual" type="cylinder" size="0.04 0.03" pos="0 0.05 0" quat="0.7071068 0.7071068 0 0"/>
          <body name="left_shoulder_roll_link" pos="-0.0055 0.0565 -0.0165" quat="0.976296 -0.216438 0 0">
            <joint name="left_shoulder_roll_joint" axis="1 0 0" range="-0.34 3.11"/>
            <inertial pos="0.000679 0.00115 -0.094076" mass="0.793"
                      fullinertia="0.0015742 0.0016973 0.0010183 2.298e-6 -7.2265e-5 -6.3691e-5"/>
            <geom class="collision" type="box" size="0.045 0.045 0.08" pos="0 0 -0.045"/>
            <body name="left_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="left_shoulder_yaw_joint" axis="0 0 1" range="-1.3 4.45"/>
              <inertial pos="0.01365 0.002767 -0.16266" mass="0.839"
                        fullinertia="0.003664 0.0040789 0.00066383 -1.0671e-5 0.00034733 7.0213e-5"/>
              <geom class="collision" type="box" size="0.03 0.03 0.08" pos="0 0 -0.08"/>
              <body name="left_elbow_link" pos="0.0185 0 -0.198">
                <joint name="left_elbow_joint" axis="0 1 0" range="-1.25 2.61"/>
                <inertial pos="0.15908 -0.000144 -0.015776" mass="0.669"
                          fullinertia="0.00042388 0.0060062 0.0060023 -3.6086e-5 0.00029293 4.664e-6"/>
                <geom class="collision" type="box" size="0.14 0.03 0.03" pos="0.18 0 -0.013"/>
                <site name="left_wrist" pos="0.28 0 -0.02"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_shoulder_pitch_link" pos="0.0055 -0.15535 0.42999" quat="0.976296 -0.216438 0 0">
          <joint name="right_shoulder_pitch_joint" axis="0 1 0" range="-2.87 2.87"/>
          <inertial pos="0.005045 -0.053657 -0.015715" mass="1.033"
                    fullinertia="0.0012985 0.00087279 0.00097338 1.7333e-5 8.683e-6 -3.9656e-5"/>
          <geom class="visual" type="cylinder" size="0.04 0.03" pos="0 -0.05 0" quat="0.7071068 0.7071068 0 0"/>
          <body name="right_shoulder_roll_link" pos="-0.0055 -0.0565 -0.0165" quat="0.976296 0.216438 0 0">
            <joint name="right_shoulder_roll_joint" axis="1 0 0" range="-3.11 0.34"/>
            <inertial pos="0.000679 -0.00115 -0.094076" mass="0.793"
                      fullinertia="0.0015742 0.0016973 0.0010183 -2.298e-6 -7.2265e-5 6.3691e-5"/>
            <geom class="collision" type="box" size="0.045 0.045 0.08" pos="0 0 -0.045"/>
            <body name="right_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="right_shoulder_yaw_joint" axis="0 0 1" range="-4.45 1.3"/>
              <inertial pos="0.01365 -0.002767 -0.16266" mass="0.839"
                        fullinertia="0.003664 0.0040789 0.00066383 1.0671e-5 0.00034733 -7.0213e-5"/>
              <geom class="collision" type="box" size="0.03 0.03 0.08" pos="0 0 -0.08"/>
              <body name="right_elbow_link" pos="0.0185 0 -0.198">
                <joint name="right_elbow_joint" axis="0 1 0" range="-1.25 2.61"/>
                <inertial pos="0.15908 0.000144 -0.015776" mass="0.669"
                          fullinertia="0.00042388 0.0060062 0.0060023 3.6086e-5 0.00029293 -4.664e-6"/>
                <geom class="collision" type="box" size="0.14 0.03 0.03" pos="0.18 0 -0.013"/>
                <site name="right_wrist" pos="0.28 0 -0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso_link" body2="left_shoulder_roll_link"/>
    <exclude body1="torso_link" body2="right_shoulder_roll_link"/>
  </contact>

  <actuator>
    <position name="left_hip_yaw_joint" joint="left_hip_yaw_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="left_hip_roll_joint" joint="left_hip_roll_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="left_hip_pitch_joint" joint="left_hip_pitch_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="left_knee_joint" joint="left_knee_joint" kp="300" kv="6" forcerange="-255 255"/>
    <position name="left_ankle_joint" joint="left_ankle_joint" kp="40" kv="2" forcerange="-34 34"/>
    <position name="right_hip_yaw_joint" joint="right_hip_yaw_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="right_hip_roll_joint" joint="right_hip_roll_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="right_hip_pitch_joint" joint="right_hip_pitch_joint" kp="200" kv="5" forcerange="-170 170"/>
    <position name="right_knee_joint" joint="right_knee_joint" kp="300" kv="6" forcerange="-255 255"/>
    <position name="right_ankle_joint" joint="right_ankle_joint" kp="40" kv="2" forcerange="-34 34"/>
    <position name="torso_joint" joint="torso_joint" kp="300" kv="6" forcerange="-170 170"/>
    <position name="left_shoulder_pitch_joint" joint="left_shoulder_pitch_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="left_shoulder_roll_joint" joint="left_shoulder_roll_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="left_shoulder_yaw_joint" joint="left_shoulder_yaw_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="left_elbow_joint" joint="left_elbow_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="right_shoulder_pitch_joint" joint="right_shoulder_pitch_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="right_shoulder_roll_joint" joint="right_shoulder_roll_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="right_shoulder_yaw_joint" joint="right_shoulder_yaw_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="right_elbow_joint" joint="right_elbow_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
  </actuator>
</mujoco>
