<!-- The board resting on an inclined face of a printed wedge (course §5.1, §10.1), by real contact. Four wedges stand on the
     table with faces at 45, 60, 75 and 90 degrees (vertical). In each wedge's frame the face is the plane z = 0 and descends
     toward +x; at its foot a ledge (perpendicular to the face) stops the board, and a lip flush with the board's top (1.6 mm) (a slot the
     board's edge slips into, as on the printed part) keeps it from tipping off the vertical face, where friction alone
     cannot hold it (mu > tan(theta)). The board is a free body: sim/ places it just above site rest_<deg> of the chosen
     wedge and lets it settle, so it ends with pitch = +deg (board X down the slope): f_body = g (-sin, 0, cos).
     The ledges use MuJoCo's default contact time constant (20 ms): with the faces' stiffer 4 ms the board chattered
     against its ledge (0.7 mg, 0.03 deg step to step in the truth on the 45 deg face); now it rests still. -->
<mujoco model="wedge">
  <include file="materials.xml"/>
  <default>
    <default class="wedge">
      <geom contype="1" conaffinity="1" material="pla_grey" friction="0.4 0.005 0.0001" solref="0.004 1"/>
    </default>
  </default>
  <worldbody>
    <light name="key" pos="0.3 -0.4 0.8" dir="-0.3 0.4 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-0.4 0.3 0.6" dir="0.4 -0.3 -0.6" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="table" type="plane" size="0.5 0.5 0.01" material="table"/>
    <camera name="front" mode="targetbody" target="board" pos="0.24 -0.34 0.17"/>
    <camera name="top" pos="0 0 0.50" xyaxes="1 0 0 0 1 0"/>
    <!-- Where the video draws the world axes X0, Y0, Z0 (size: the world axes' length, the body axes'); no physics. -->
    <site name="axes0" pos="0.06 -0.21 0.0005" size="0.03 0.032" rgba="0 0 0 0"/>
    <!-- 45 deg face. -->
      <geom class="part" type="box" size="0.006 0.012 0.0130" pos="-0.0283 -0.150 0.0130" material="pla_grey"/>
    <body name="wedge_45" pos="0 -0.150 0.0119" euler="0 45 0">
      <geom name="face_45" class="wedge" type="box" size="0.033 0.015 0.005" pos="-0.033 0 -0.005"/>
      <geom name="ledge_45" class="wedge" solref="0.02 1" type="box" size="0.002 0.015 0.0078" pos="0.002 0 -0.0022"/>
      <geom name="lip_45" class="wedge" type="box" size="0.005 0.015 0.0020" pos="-0.003 0 0.0036"/>
      <site name="rest_45" pos="-0.020 0 0" size="0.001" rgba="0 0 0 0"/>
    </body>
    <!-- 60 deg face. -->
      <geom class="part" type="box" size="0.006 0.012 0.0157" pos="-0.0237 -0.050 0.0157" material="pla_grey"/>
    <body name="wedge_60" pos="0 -0.050 0.0105" euler="0 60 0">
      <geom name="face_60" class="wedge" type="box" size="0.033 0.015 0.005" pos="-0.033 0 -0.005"/>
      <geom name="ledge_60" class="wedge" solref="0.02 1" type="box" size="0.002 0.015 0.0078" pos="0.002 0 -0.0022"/>
      <geom name="lip_60" class="wedge" type="box" size="0.005 0.015 0.0020" pos="-0.003 0 0.0036"/>
      <site name="rest_60" pos="-0.020 0 0" size="0.001" rgba="0 0 0 0"/>
    </body>
    <!-- 75 deg face. -->
      <geom class="part" type="box" size="0.006 0.012 0.0174" pos="-0.0174 0.050 0.0174" material="pla_grey"/>
    <body name="wedge_75" pos="0 0.050 0.0085" euler="0 75 0">
      <geom name="face_75" class="wedge" type="box" size="0.033 0.015 0.005" pos="-0.033 0 -0.005"/>
      <geom name="ledge_75" class="wedge" solref="0.02 1" type="box" size="0.002 0.015 0.0078" pos="0.002 0 -0.0022"/>
      <geom name="lip_75" class="wedge" type="box" size="0.005 0.015 0.0020" pos="-0.003 0 0.0036"/>
      <site name="rest_75" pos="-0.020 0 0" size="0.001" rgba="0 0 0 0"/>
    </body>
    <!-- 90 deg face. -->
      <geom class="part" type="box" size="0.006 0.012 0.0180" pos="-0.0100 0.150 0.0180" material="pla_grey"/>
    <body name="wedge_90" pos="0 0.150 0.0060" euler="0 90 0">
      <geom name="face_90" class="wedge" type="box" size="0.033 0.015 0.005" pos="-0.033 0 -0.005"/>
      <geom name="ledge_90" class="wedge" solref="0.02 1" type="box" size="0.002 0.015 0.0078" pos="0.002 0 -0.0022"/>
      <geom name="lip_90" class="wedge" type="box" size="0.005 0.015 0.0020" pos="-0.003 0 0.0036"/>
      <site name="rest_90" pos="-0.020 0 0" size="0.001" rgba="0 0 0 0"/>
    </body>
    <body name="board" pos="0 0 0.05">
      <freejoint name="board_free"/>
      <include file="board.xml"/>
    </body>
  </worldbody>
  <include file="sensors.xml"/>
</mujoco>
