<mujoco model="spine_mj_cervical">
  <compiler angle="radian" meshdir="../../assets/meshes"/>

  <option timestep="5e-05" integrator="RK4"/>

  <asset>
    <mesh name="head" content_type="model/stl" file="cervical_head.stl"/>
    <mesh name="C1" content_type="model/stl" file="cervical_C1.stl"/>
    <mesh name="C2" content_type="model/stl" file="cervical_C2.stl"/>
    <mesh name="C3" content_type="model/stl" file="cervical_C3.stl"/>
    <mesh name="C4" content_type="model/stl" file="cervical_C4.stl"/>
    <mesh name="C5" content_type="model/stl" file="cervical_C5.stl"/>
    <mesh name="C6" content_type="model/stl" file="cervical_C6.stl"/>
    <mesh name="C7" content_type="model/stl" file="cervical_C7.stl"/>
    <mesh name="T1" content_type="model/stl" file="cervical_T1.stl"/>
  </asset>

  <worldbody>
    <body name="T1" pos="0.00348787 0 0.00654655" quat="0.970195 0 0.242326 0">
      <inertial pos="-6.741e-06 0 4.9544e-05" quat="0.5 0.5 -0.5 0.5" mass="0.22" diaginertia="0.00043 0.00022 0.00022"/>
      <geom name="T1_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="T1"/>
      <site name="C7_T1_inf" size="0.0015" pos="0.00738637 0 0.00801898" quat="0.99844 0 -0.055828 0" group="3" rgba="0.9 0.2 0.2 1"/>
      <body name="C7" pos="-0.00328306 0 0.017503" quat="0.99707 0 -0.0764922 0">
        <inertial pos="5.46e-07 0 4.9997e-05" quat="0.5 0.5 -0.5 0.5" mass="0.22" diaginertia="0.00043 0.00022 0.00022"/>
        <joint name="C7_tx" type="slide" axis="1 0 0"/>
        <joint name="C7_ty" type="slide" axis="0 1 0"/>
        <joint name="C7_tz" type="slide"/>
        <joint name="C7_rot" type="ball"/>
        <geom name="C7_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C7"/>
        <site name="C6_C7_inf" size="0.0015" pos="0.00929343 0 0.00849895" quat="0.999992 0 0.0040877 0" group="3" rgba="0.9 0.2 0.2 1"/>
        <site name="C7_T1_sup" size="0.0015" pos="0.00929944 0 -0.00925218" quat="0.999786 0 0.0207085 0" group="3" rgba="0.9 0.2 0.2 1"/>
        <body name="C6" pos="-0.000152785 0 0.018474" quat="0.999999 0 -0.00136864 0">
          <inertial pos="-2.544e-06 0 4.9935e-05" quat="0.5 0.5 -0.5 0.5" mass="0.24" diaginertia="0.00047 0.00024 0.00024"/>
          <joint name="C6_tx" type="slide" axis="1 0 0"/>
          <joint name="C6_ty" type="slide" axis="0 1 0"/>
          <joint name="C6_tz" type="slide"/>
          <joint name="C6_rot" type="ball"/>
          <geom name="C6_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C6"/>
          <site name="C5_C6_inf" size="0.0015" pos="0.00963591 0 0.00739995" quat="0.999878 0 -0.0156311 0" group="3" rgba="0.9 0.2 0.2 1"/>
          <site name="C6_C7_sup" size="0.0015" pos="0.0097873 0 -0.00736147" quat="0.999985 0 0.00545632 0" group="3" rgba="0.9 0.2 0.2 1"/>
          <body name="C5" pos="-0.0023819 0 0.0171713" quat="0.999475 0 -0.032409 0">
            <inertial pos="-4.9948e-05 0 -2.27e-06" quat="0.5 0.5 -0.5 0.5" mass="0.23" diaginertia="0.00045 0.00023 0.00023"/>
            <joint name="C5_tx" type="slide" axis="1 0 0"/>
            <joint name="C5_ty" type="slide" axis="0 1 0"/>
            <joint name="C5_tz" type="slide"/>
            <joint name="C5_rot" type="ball"/>
            <geom name="C5_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C5"/>
            <site name="C4_C5_inf" size="0.0015" pos="0.00853664 0 0.00709495" quat="0.999646 0 -0.0265926 0" group="3" rgba="0.9 0.2 0.2 1"/>
            <site name="C5_C6_sup" size="0.0015" pos="0.00919051 0 -0.0072902" quat="0.999859 0 0.0167822 0" group="3" rgba="0.9 0.2 0.2 1"/>
            <body name="C4" pos="-0.00269935 0 0.0172569" quat="0.998183 0 -0.0602524 0">
              <inertial pos="-2.873e-06 0 4.9917e-05" quat="0.5 0.5 -0.5 0.5" mass="0.23" diaginertia="0.00044 0.00023 0.00023"/>
              <joint name="C4_tx" type="slide" axis="1 0 0"/>
              <joint name="C4_ty" type="slide" axis="0 1 0"/>
              <joint name="C4_tz" type="slide"/>
              <joint name="C4_rot" type="ball"/>
              <geom name="C4_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C4"/>
              <site name="C3_C4_inf" size="0.0015" pos="0.00763736 0 0.00740106" quat="0.999298 0 -0.0374631 0" group="3" rgba="0.9 0.2 0.2 1"/>
              <site name="C4_C5_sup" size="0.0015" pos="0.00818645 0 -0.00649034" quat="0.999432 0 0.0336868 0" group="3" rgba="0.9 0.2 0.2 1"/>
              <body name="C3" pos="-0.00220762 0 0.0179807" quat="0.993317 0 -0.11542 0">
                <inertial pos="6.926e-06 0 4.9518e-05" quat="0.5 0.5 -0.5 0.5" mass="0.24" diaginertia="0.00046 0.00024 0.00024"/>
                <joint name="C3_tx" type="slide" axis="1 0 0"/>
                <joint name="C3_ty" type="slide" axis="0 1 0"/>
                <joint name="C3_tz" type="slide"/>
                <joint name="C3_rot" type="ball"/>
                <geom name="C3_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C3"/>
                <site name="C2_C3_inf" size="0.0015" pos="0.00785952 0 0.00601939" quat="0.994993 0 0.0999457 0" group="3" rgba="0.9 0.2 0.2 1"/>
                <site name="C3_C4_sup" size="0.0015" pos="0.00722963 0 -0.00823073" quat="0.996943 0 0.0781263 0" group="3" rgba="0.9 0.2 0.2 1"/>
                <body name="C2" pos="0.00126335 0 0.0207062" quat="0.994126 0 0.108225 0">
                  <inertial pos="4.9974e-05 0 -1.602e-06" quat="0.5 0.5 -0.5 0.5" mass="0.25" diaginertia="0.00048 0.00025 0.00025"/>
                  <joint name="C2_tx" type="slide" axis="1 0 0"/>
                  <joint name="C2_ty" type="slide" axis="0 1 0"/>
                  <joint name="C2_tz" type="slide"/>
                  <joint name="C2_rot" type="ball"/>
                  <geom name="C2_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C2"/>
                  <site name="C1_C2_inf" size="0.0015" pos="-0.00431755 0 0.0183723" quat="0.999996 0 -0.00289218 0" group="3" rgba="0.9 0.2 0.2 1"/>
                  <site name="C2_C3_sup" size="0.0015" pos="0.00824577 0 -0.00806829" quat="0.999965 0 -0.0083242 0" group="3" rgba="0.9 0.2 0.2 1"/>
                  <body name="C1" pos="-0.0250419 0 0.00907985" quat="0.999983 0 -0.00578434 0">
                    <inertial pos="0.0238007 0 0.00445977" quat="0.5 0.5 -0.5 0.5" mass="0.22" diaginertia="0.00042 0.00022 0.00022"/>
                    <joint name="C1_tx" type="slide" axis="1 0 0"/>
                    <joint name="C1_ty" type="slide" axis="0 1 0"/>
                    <joint name="C1_tz" type="slide"/>
                    <joint name="C1_rot" type="ball"/>
                    <geom name="C1_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="C1"/>
                    <site name="C0_C1_inf" size="0.0015" pos="0.0208988 0 0.00905958" quat="0.999533 0 -0.0305446 0" group="3" rgba="0.9 0.2 0.2 1"/>
                    <site name="C1_C2_sup" size="0.0015" pos="0.0208305 0 0.00905203" quat="0.999996 0 0.00289218 0" group="3" rgba="0.9 0.2 0.2 1"/>
                    <body name="head" pos="0.0185309 0 0.0170128" quat="0.998134 0 -0.0610606 0">
                      <inertial pos="0.023 0 0.055" quat="0.929172 0 -0.369647 0" mass="4.69" diaginertia="0.0248113 0.0236 0.0105887"/>
                      <joint name="head_tx" type="slide" axis="1 0 0"/>
                      <joint name="head_ty" type="slide" axis="0 1 0"/>
                      <joint name="head_tz" type="slide"/>
                      <joint name="head_rot" type="ball"/>
                      <geom name="head_bone" pos="-1.21431e-16 0 -2.91434e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="head"/>
                      <site name="C0_C1_sup" size="0.0015" pos="0.0013808 0 -0.0081826" quat="0.999533 0 0.0305446 0" group="3" rgba="0.9 0.2 0.2 1"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
