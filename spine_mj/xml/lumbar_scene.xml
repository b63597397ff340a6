<mujoco model="spine_mj_lumbar scene">
  <include file="lumbar.xml"/>
  <statistic center="0.02 0 0.089" extent="0.25"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="90" elevation="-10"/>
  </visual>
  <asset>
    <texture type="2d" name="grid" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
      width="300" height="300"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <light pos="0.3 -0.5 0.6" dir="-0.3 0.5 -0.6" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.052" size="0.5 0.5 0.05" material="grid"/>
    <camera name="side" pos="0.02 -0.6 0.089" xyaxes="1 0 0 0 0 1"/>
    <camera name="front" pos="0.6 0 0.089" xyaxes="0 1 0 0 0 1"/>
  </worldbody>
</mujoco>
