<!--
  Unitree H1-2, 21 actuated DoF, written for humanoid_gym from the published inertial and kinematic
  numbers of the SkillBlender training asset (h1_2_simplified_modified.urdf, SkillBlender commit
  63d43fc, 67.3676 kg with the two fixed Inspire hands); see ../shared/reference/robots_h1_2.md and
  robots.md in the project history. Primitive geoms only, no meshes.

  Locked / merged as in SkillBlender's 21-DoF asset: *_elbow_roll_joint, *_wrist_pitch_joint,
  *_wrist_yaw_joint, the Inspire-hand base joint and its 12 finger joints per side are fixed, and
  elbow_roll + wrist_pitch + wrist_yaw + hand (+ fingers) are merged into *_elbow_pitch_link
  (2.1738 / 2.17379 kg; the right forearm is slightly asymmetric because the URDF does not mirror the
  elbow_roll COM). The massless logo_link and imu_link are merged into torso_link (imu kept as a site).
  Hip order is yaw -> pitch -> roll (hip pitch and roll frames coincide).

  Colliders: pelvis capsule, thigh/shank/upper-arm capsules, torso box + head sphere, shoulder-roll
  capsule, forearm box (= the SkillBlender training box), foot box with the sole at z = -0.045 in the
  ankle_roll frame (the published primitive: footprint x [-0.086, 0.174], y +-0.043). The hands have no
  collider (as in SkillBlender's training set); they are a visual box only.
  Armature 0.001 = unitree_rl_gym h1_2_config.py (SkillBlender itself uses 0).

  Conventions shared by every robot of the project (the env finds everything by name):
    root body "pelvis" with the free joint "floating_base";
    one <position> actuator per hinge, named like its joint, kp / kv = the reference PD gains,
    forcerange = 0.85 x the URDF effort (the reference torque clip);
    sites "left_wrist", "right_wrist" (end effectors = *_wrist_yaw_link frames), "left_foot",
    "right_foot" (foot-body origins), "torso" (torso-body origin) and "imu".
  Geom classes: "collision" (contacts, no mass: <inertial> alone sets the dynamics) and "visual"
  (no contacts, no mass).
-->
<mujoco model="h1_2">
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
    <body name="pelvis" pos="0 0 1.05">
      <freejoint name="floating_base"/>
      <inertial pos="-0.0004 3.7e-5 -0.046864" mass="5.983"
                fullinertia="0.049168 0.0090258 0.053156 -1.9869e-5 -4.846e-5 3.431e-6"/>
      <geom class="collision" type="capsule" size="0.05" fromto="0 -0.1 -0.05 0 0.1 -0.05"/>

      <!-- left leg -->
      <body name="left_hip_yaw_link" pos="0 0.0875 -0.1632">
        <joint name="left_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="0 -0.026197 0.006647" mass="2.829"
                  fullinertia="0.0045536 0.0056887 0.0035489 5e-9 8.17e-7 -0.00034516"/>
        <geom class="visual" type="cylinder" size="0.06 0.07" pos="0 -0.008 0.008"/>
        <body name="left_hip_pitch_link" pos="0 0.0755 0">
          <joint name="left_hip_pitch_joint" axis="0 1 0" range="-3.14 2.5"/>
          <inertial pos="-0.00781 -0.004724 -6.3e-5" mass="2.92"
                    fullinertia="0.0055947 0.0038626 0.0044506 0.00014331 -1.1847e-5 -9.607e-6"/>
          <geom class="visual" type="cylinder" size="0.06 0.065" pos="-0.002 -0.003 0" quat="0.7071068 0.7071068 0 0"/>
          <body name="left_hip_roll_link" pos="0 0 0">
            <joint name="left_hip_roll_joint" axis="1 0 0" range="-0.43 3.14"/>
            <inertial pos="0.004171 -0.008576 -0.194509" mass="4.962"
                      fullinertia="0.046306 0.047955 0.0089145 -0.00032263 -0.0011997 0.00028815"/>
            <geom class="collision" type="capsule" size="0.05" fromto="0 0 -0.02 0 0 -0.4"/>
            <body name="left_knee_link" pos="0 0 -0.4">
              <joint name="left_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="0.000179 0.000121 -0.168936" mass="3.839"
                        fullinertia="0.039002 0.039042 0.0050298 -7.2364e-5 -0.00079451 -1.8663e-5"/>
              <geom class="collision" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.37"/>
              <body name="left_ankle_pitch_link" pos="0 0 -0.4">
                <joint name="left_ankle_pitch_joint" axis="0 1 0" range="-0.897334 0.523598"/>
                <inertial pos="-0.000294 0 -0.010794" mass="0.102"
                          fullinertia="2.3944e-5 2.1837e-5 1.3414e-5 0 1.21e-7 0"/>
                <geom class="visual" type="box" size="0.015 0.02 0.024" pos="-0.004 0 -0.008"/>
                <body name="left_ankle_roll_link" pos="0 0 -0.02">
                  <joint name="left_ankle_roll_joint" axis="1 0 0" range="-0.261799 0.261799"/>
                  <inertial pos="0.029589 0 -0.015973" mass="0.747"
                            fullinertia="0.00064883 0.0034353 0.0035833 0 0.00015838 0"/>
                  <!-- sole at z = -0.045 (SkillBlender sole plane), footprint = foot-mesh AABB -->
                  <geom class="foot" type="box" size="0.13 0.043 0.0125" pos="0.044 0 -0.0325"/>
                  <site name="left_foot" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg -->
      <body name="right_hip_yaw_link" pos="0 -0.0875 -0.1632">
        <joint name="right_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="0 0.026197 0.006647" mass="2.829"
                  fullinertia="0.0045536 0.0056887 0.0035489 -5e-9 8.17e-7 0.00034516"/>
        <geom class="visual" type="cylinder" size="0.06 0.07" pos="0 0.008 0.008"/>
        <body name="right_hip_pitch_link" pos="0 -0.0755 0">
          <joint name="right_hip_pitch_joint" axis="0 1 0" range="-3.14 2.5"/>
          <inertial pos="-0.00781 0.004724 -6.3e-5" mass="2.92"
                    fullinertia="0.0055947 0.0038626 0.0044506 -0.00014331 -1.1847e-5 9.607e-6"/>
          <geom class="visual" type="cylinder" size="0.06 0.065" pos="-0.002 0.003 0" quat="0.7071068 0.7071068 0 0"/>
          <body name="right_hip_roll_link" pos="0 0 0">
            <joint name="right_hip_roll_joint" axis="1 0 0" range="-3.14 0.43"/>
            <inertial pos="0.004171 0.008576 -0.194509" mass="4.962"
                      fullinertia="0.046306 0.047955 0.0089145 0.00032263 -0.0011997 -0.00028815"/>
            <geom class="collision" type="capsule" size="0.05" fromto="0 0 -0.02 0 0 -0.4"/>
            <body name="right_knee_link" pos="0 0 -0.4">
              <joint name="right_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="0.000179 -0.000121 -0.168936" mass="3.839"
                        fullinertia="0.039002 0.039042 0.0050298 7.2364e-5 -0.00079451 1.8663e-5"/>
              <geom class="collision" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.37"/>
              <body name="right_ankle_pitch_link" pos="0 0 -0.4">
                <joint name="right_ankle_pitch_joint" axis="0 1 0" range="-0.897334 0.523598"/>
                <inertial pos="-0.000294 0 -0.010794" mass="0.102"
                          fullinertia="2.3944e-5 2.1837e-5 1.3414e-5 0 1.21e-7 0"/>
                <geom class="visual" type="box" size="0.015 0.02 0.024" pos="-0.004 0 -0.008"/>
                <body name="right_ankle_roll_link" pos="0 0 -0.02">
                  <joint name="right_ankle_roll_joint" axis="1 0 0" range="-0.261799 0.261799"/>
                  <inertial pos="0.029589 0 -0.015973" mass="0.747"
                            fullinertia="0.00064883 0.0034353 0.0035833 0 0.00015838 0"/>
                  <geom class="foot" type="box" size="0.13 0.043 0.0125" pos="0.044 0 -0.0325"/>
                  <site name="right_foot" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- torso and arms (torso frame origin = pelvis origin) -->
      <body name="torso_link" pos="0 0 0">
        <joint name="torso_joint" axis="0 0 1" range="-2.35 2.35"/>
        <inertial pos="0.000489 0.002797 0.20484" mass="17.789"
                  fullinertia="0.4873 0.40963 0.12785 -0.00053763 0.0020276 -0.00074582"/>
        <geom class="collision" type="box" size="0.07 0.1 0.22" pos="0 0 0.25"/>
        <geom class="collision" type="sphere" size="0.073" pos="0.045 0 0.68"/>
        <site name="torso" pos="0 0 0"/>
        <site name="imu" pos="-0.0423387 0.00166 0.152067"/>

        <body name="left_shoulder_pitch_link" pos="0 0.14806 0.42333" quat="0.991445 0.130526 0 0">
          <joint name="left_shoulder_pitch_joint" axis="0 1 0" range="-3.14 1.57"/>
          <inertial pos="0.003053 0.06042 -0.0059" mass="1.327"
                    fullinertia="0.00058661 0.0003989 0.00052936 -2.0157e-5 2.985e-6 2.238e-5"/>
          <geom class="visual" type="cylinder" size="0.045 0.055" pos="-0.003 0.05 -0.006" quat="0.7071068 0.7071068 0 0"/>
          <body name="left_shoulder_roll_link" pos="0.0342 0.061999 -0.0060011" quat="0.991445 -0.130526 0 0">
            <joint name="left_shoulder_roll_joint" axis="1 0 0" range="-0.38 3.4"/>
            <inertial pos="-0.030932 -1e-6 -0.10609" mass="1.393"
                      fullinertia="0.0018408 0.0019346 0.00061773 3.98e-7 -0.00048324 1.61e-7"/>
            <geom class="collision" type="capsule" size="0.045" fromto="-0.0342 0 -0.04 -0.0342 0 -0.1"/>
            <body name="left_shoulder_yaw_link" pos="-0.0342 0 -0.1456">
              <joint name="left_shoulder_yaw_joint" axis="0 0 1" range="-2.66 3.01"/>
              <inertial pos="0.004583 0.001128 -0.001128" mass="1.505"
                        fullinertia="0.004199 0.0043139 0.00065755 -1.7786e-5 0.00018372 9.278e-5"/>
              <geom class="collision" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.2"/>
              <body name="left_elbow_pitch_link" pos="0.006 0.0329 -0.182">
                <joint name="left_elbow_pitch_joint" axis="0 1 0" range="-0.95 3.18"/>
                <!-- merged: elbow_roll, wrist_pitch, wrist_yaw, Inspire hand base + 12 finger links -->
                <inertial pos="0.170804 -0.0326304 -0.010779" mass="2.1738"
                          fullinertia="0.001062 0.017842 0.017702 0.00061638 8.1926e-5 5.5775e-6"/>
                <geom class="collision" type="box" size="0.16 0.03 0.03" pos="0.15 -0.035 -0.01"/>
                <geom class="visual" type="box" size="0.085 0.015 0.04" pos="0.365 -0.0329 -0.011"/>
                <site name="left_wrist" pos="0.226 -0.0329 -0.011"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_shoulder_pitch_link" pos="0 -0.14806 0.42333" quat="0.991445 -0.130526 0 0">
          <joint name="right_shoulder_pitch_joint" axis="0 1 0" range="-3.14 1.57"/>
          <inertial pos="0.003053 -0.06042 -0.0059" mass="1.327"
                    fullinertia="0.00058661 0.0003989 0.00052936 2.0157e-5 2.985e-6 -2.238e-5"/>
          <geom class="visual" type="cylinder" size="0.045 0.055" pos="-0.003 -0.05 -0.006" quat="0.7071068 0.7071068 0 0"/>
          <body name="right_shoulder_roll_link" pos="0.0342 -0.061999 -0.0060011" quat="0.991445 0.130526 0 0">
            <joint name="right_shoulder_roll_joint" axis="1 0 0" range="-3.4 0.38"/>
            <inertial pos="-0.030932 1e-6 -0.10609" mass="1.393"
                      fullinertia="0.0018408 0.0019346 0.00061773 -3.98e-7 -0.00048324 -1.61e-7"/>
            <geom class="collision" type="capsule" size="0.045" fromto="-0.0342 0 -0.04 -0.0342 0 -0.1"/>
            <body name="right_shoulder_yaw_link" pos="-0.0342 0 -0.1456">
              <joint name="right_shoulder_yaw_joint" axis="0 0 1" range="-3.01 2.66"/>
              <inertial pos="0.004583 -0.001128 -0.001128" mass="1.505"
                        fullinertia="0.004199 0.0043139 0.00065755 1.7786e-5 0.00018372 -9.278e-5"/>
              <geom class="collision" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.2"/>
              <body name="right_elbow_pitch_link" pos="0.006 -0.0329 -0.182">
                <joint name="right_elbow_pitch_joint" axis="0 1 0" range="-0.95 3.18"/>
                <!-- merged: elbow_roll, wrist_pitch, wrist_yaw, Inspire hand base + 12 finger links -->
                <inertial pos="0.1708 0.0312267 -0.0107894" mass="2.17379"
                          fullinertia="0.0010581 0.017836 0.017698 -0.00064768 8.6736e-5 -7.997e-7"/>
                <geom class="collision" type="box" size="0.16 0.03 0.03" pos="0.15 0.035 -0.01"/>
                <geom class="visual" type="box" size="0.085 0.015 0.04" pos="0.365 0.0329 -0.011"/>
                <site name="right_wrist" pos="0.226 0.0329 -0.011"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="left_hip_yaw_joint" joint="left_hip_yaw_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="left_hip_pitch_joint" joint="left_hip_pitch_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="left_hip_roll_joint" joint="left_hip_roll_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="left_knee_joint" joint="left_knee_joint" kp="300" kv="4" forcerange="-255 255"/>
    <position name="left_ankle_pitch_joint" joint="left_ankle_pitch_joint" kp="40" kv="2" forcerange="-51 51"/>
    <position name="left_ankle_roll_joint" joint="left_ankle_roll_joint" kp="40" kv="2" forcerange="-34 34"/>
    <position name="right_hip_yaw_joint" joint="right_hip_yaw_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="right_hip_pitch_joint" joint="right_hip_pitch_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="right_hip_roll_joint" joint="right_hip_roll_joint" kp="200" kv="2.5" forcerange="-170 170"/>
    <position name="right_knee_joint" joint="right_knee_joint" kp="300" kv="4" forcerange="-255 255"/>
    <position name="right_ankle_pitch_joint" joint="right_ankle_pitch_joint" kp="40" kv="2" forcerange="-51 51"/>
    <position name="right_ankle_roll_joint" joint="right_ankle_roll_joint" kp="40" kv="2" forcerange="-34 34"/>
    <position name="torso_joint" joint="torso_joint" kp="300" kv="6" forcerange="-170 170"/>
    <position name="left_shoulder_pitch_joint" joint="left_shoulder_pitch_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="left_shoulder_roll_joint" joint="left_shoulder_roll_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="left_shoulder_yaw_joint" joint="left_shoulder_yaw_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="left_elbow_pitch_joint" joint="left_elbow_pitch_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="right_shoulder_pitch_joint" joint="right_shoulder_pitch_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="right_shoulder_roll_joint" joint="right_shoulder_roll_joint" kp="100" kv="2" forcerange="-34 34"/>
    <position name="right_shoulder_yaw_joint" joint="right_shoulder_yaw_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
    <position name="right_elbow_pitch_joint" joint="right_elbow_pitch_joint" kp="100" kv="2" forcerange="-15.3 15.3"/>
  </actuator>
</mujoco>
