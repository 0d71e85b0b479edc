<!-- Copied from the project's conformance set (conformance/arm/scara2_mujoco.xml, the model the
     golden files tests/data/mujoco_*.csv were generated with); used by mujoco_step_speed.py. -->
<!-- MJCF of the 2-DOF planar SCARA (paper Table 1). Vertical joint axes, gravity -z
     (no joint torque). armature = j*kr^2 = 5e-5*100^2 = 0.5 kg m^2 on each joint,
     damping = viscous friction mu (11.5, 6.0 N m s/rad). Contacts disabled.
     Links 3 and 4 are bodies welded at the tip of link 2 (mass m3, m4; izz i3, i4).
     ixx/iyy = izz only to satisfy the triangle inequality; irrelevant in the plane.
     Actuators: direct joint torque motors (gear 1, unlimited): ctrl = tau. -->
<mujoco model="scara2">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="1e-4" integrator="RK4" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="joint1" type="hinge" axis="0 0 1" armature="0.5" damping="11.5"/>
      <inertial pos="0.118 0 0" mass="11.40" diaginertia="0.23 0.23 0.23"/>
      <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02" contype="0" conaffinity="0"/>
      <body name="link2" pos="0.25 0 0">
        <joint name="joint2" type="hinge" axis="0 0 1" armature="0.5" damping="6.0"/>
        <inertial pos="0.116 0 0" mass="19.50" diaginertia="0.16 0.16 0.16"/>
        <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="link3" pos="0.25 0 0">
          <inertial pos="0 0 0" mass="2.00" diaginertia="0.10 0.10 0.10"/>
          <body name="link4" pos="0 0 0">
            <inertial pos="0 0 0" mass="1.50" diaginertia="0.10 0.10 0.10"/>
            <site name="tip" pos="0 0 0" size="0.01"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="tau1" joint="joint1" gear="1"/>
    <motor name="tau2" joint="joint2" gear="1"/>
  </actuator>
</mujoco>
