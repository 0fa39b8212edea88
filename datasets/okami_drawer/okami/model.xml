<mujoco model="base">
  <compiler angle="radian" meshdir="meshes/"/>

  <option impratio="20" density="1.2" viscosity="2e-05" cone="elliptic">
    <flag multiccd="enable"/>
  </option>

  <size njmax="5000" nconmax="5000"/>

  <visual>
    <quality offsamples="0"/>
    <map znear="0.001"/>
  </visual>

  <asset>
    <texture type="skybox" colorspace="auto" builtin="gradient" rgb1="0.9 0.9 1" rgb2="0.2 0.3 0.4" width="256" height="1536"/>
    <texture type="2d" colorspace="sRGB" name="texplane" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/textures/light-gray-floor-tile.png"/>
    <texture type="cube" colorspace="linear" name="tex-ceramic" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/textures/ceramic.png"/>
    <texture type="cube" colorspace="linear" name="tex-steel-brushed" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/textures/steel-brushed.png"/>
    <texture type="2d" colorspace="linear" name="tex-light-gray-plaster" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/textures/light-gray-plaster.png"/>
    <texture type="cube" colorspace="auto" name="textable" builtin="flat" rgb1="0.5 0.5 0.5" width="512" height="3072"/>
    <texture type="cube" colorspace="auto" name="robot0_body" builtin="flat" mark="cross" rgb1="0.8 0.6 0.4" rgb2="0.8 0.6 0.4" markrgb="1 1 1" width="128" height="768"/>
    <texture type="2d" colorspace="auto" name="robot0_grid" builtin="checker" rgb1="0.1 0.2 0.3" rgb2="0.2 0.3 0.4" width="512" height="512"/>
    <material name="floorplane" texture="texplane" texuniform="true" texrepeat="2 2" specular="0" shininess="0" reflectance="0.01"/>
    <material name="table_ceramic" texture="tex-ceramic" specular="0.2" shininess="0"/>
    <material name="table_legs_metal" texture="tex-steel-brushed" shininess="0.8" reflectance="0.8"/>
    <material name="walls_mat" texture="tex-light-gray-plaster" texuniform="true" texrepeat="3 3" specular="0.1" shininess="0.1"/>
    <material name="table_mat" texture="textable"/>
    <material name="robot0_LightGrey" specular="0.9" shininess="0.9" rgba="0.4 0.4 0.4 1"/>
    <material name="robot0_Purple" specular="0.9" shininess="0.9" rgba="0.58 0.42 0.58 1"/>
    <material name="robot0_Black" specular="0.9" shininess="0.9" rgba="0.1 0.1 0.1 1"/>
    <material name="robot0_body" texture="robot0_body" texuniform="true" rgba="0.8 0.6 0.4 1"/>
    <material name="robot0_grid" texture="robot0_grid" texuniform="true" reflectance="0.02"/>
    <material name="gripper0_right_site_right_hand" rgba="0.1882 0.1882 0.1882 0"/>
    <material name="gripper0_right_r_base_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_thumb_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_index_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_middle_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_ring_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_pinky_material" rgba="0 0 0 1"/>
    <material name="gripper0_right_r_thumb_distal_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_site_left_hand" rgba="0.1882 0.1882 0.1882 0"/>
    <material name="gripper0_left_l_base_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_thumb_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_index_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_middle_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_ring_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_pinky_material" rgba="0 0 0 1"/>
    <material name="gripper0_left_l_thumb_distal_material" rgba="0 0 0 1"/>
    <mesh name="robot0_base" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/base.STL"/>
    <mesh name="robot0_l_thigh_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_thigh_roll.STL"/>
    <mesh name="robot0_l_thigh_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_thigh_yaw.STL"/>
    <mesh name="robot0_l_thigh_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_thigh_pitch.STL"/>
    <mesh name="robot0_l_shank_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_shank_pitch.STL"/>
    <mesh name="robot0_l_foot_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_foot_pitch.STL"/>
    <mesh name="robot0_l_foot_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_foot_roll.STL"/>
    <mesh name="robot0_r_thigh_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_thigh_roll.STL"/>
    <mesh name="robot0_r_thigh_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_thigh_yaw.STL"/>
    <mesh name="robot0_r_thigh_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_thigh_pitch.STL"/>
    <mesh name="robot0_r_shank_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_shank_pitch.STL"/>
    <mesh name="robot0_r_foot_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_foot_pitch.STL"/>
    <mesh name="robot0_r_foot_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_foot_roll.STL"/>
    <mesh name="robot0_torso_waist_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/waist_yaw.STL"/>
    <mesh name="robot0_torso_waist_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/waist_pitch.STL"/>
    <mesh name="robot0_torso_waist_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/torso.STL"/>
    <mesh name="robot0_head_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/head_yaw.STL"/>
    <mesh name="robot0_head_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/head_roll.STL"/>
    <mesh name="robot0_head_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/head_pitch.STL"/>
    <mesh name="robot0_l_upper_arm_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_upper_arm_pitch.STL"/>
    <mesh name="robot0_l_upper_arm_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_upper_arm_roll.STL"/>
    <mesh name="robot0_l_upper_arm_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_upper_arm_yaw.STL"/>
    <mesh name="robot0_l_lower_arm_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_lower_arm_pitch.STL"/>
    <mesh name="robot0_l_hand_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_hand_yaw.STL"/>
    <mesh name="robot0_l_hand_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_hand_roll.STL"/>
    <mesh name="robot0_l_hand_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/l_hand_pitch.STL"/>
    <mesh name="robot0_r_upper_arm_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_upper_arm_pitch.STL"/>
    <mesh name="robot0_r_upper_arm_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_upper_arm_roll.STL"/>
    <mesh name="robot0_r_upper_arm_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_upper_arm_yaw.STL"/>
    <mesh name="robot0_r_lower_arm_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_lower_arm_pitch.STL"/>
    <mesh name="robot0_r_hand_yaw" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_hand_yaw.STL"/>
    <mesh name="robot0_r_hand_roll" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_hand_roll.STL"/>
    <mesh name="robot0_r_hand_pitch" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/robots/gr1/meshes/r_hand_pitch.STL"/>
    <mesh name="gripper0_right_r_palm_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_base_link.STL"/>
    <mesh name="gripper0_right_r_palm_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_base_link.STL"/>
    <mesh name="gripper0_right_r_thumb_proximal_1_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link11.STL"/>
    <mesh name="gripper0_right_r_thumb_proximal_1_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link11.STL"/>
    <mesh name="gripper0_right_r_thumb_proximal_2_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link12.STL"/>
    <mesh name="gripper0_right_r_thumb_proximal_2_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link12.STL"/>
    <mesh name="gripper0_right_r_thumb_middle_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link13.STL"/>
    <mesh name="gripper0_right_r_thumb_middle_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link13.STL"/>
    <mesh name="gripper0_right_r_thumb_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link14.STL"/>
    <mesh name="gripper0_right_r_thumb_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link14.STL"/>
    <mesh name="gripper0_right_r_index_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link15.STL"/>
    <mesh name="gripper0_right_r_index_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link15.STL"/>
    <mesh name="gripper0_right_r_index_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link16.STL"/>
    <mesh name="gripper0_right_r_index_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link16.STL"/>
    <mesh name="gripper0_right_r_middle_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link17.STL"/>
    <mesh name="gripper0_right_r_middle_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link17.STL"/>
    <mesh name="gripper0_right_r_middle_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link18.STL"/>
    <mesh name="gripper0_right_r_middle_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link18.STL"/>
    <mesh name="gripper0_right_r_ring_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link19.STL"/>
    <mesh name="gripper0_right_r_ring_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link19.STL"/>
    <mesh name="gripper0_right_r_ring_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link20.STL"/>
    <mesh name="gripper0_right_r_ring_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link20.STL"/>
    <mesh name="gripper0_right_r_pinky_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link21.STL"/>
    <mesh name="gripper0_right_r_pinky_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link21.STL"/>
    <mesh name="gripper0_right_r_pinky_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link22.STL"/>
    <mesh name="gripper0_right_r_pinky_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/rh_Link22.STL"/>
    <mesh name="gripper0_left_l_palm_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_base_link.STL"/>
    <mesh name="gripper0_left_l_palm_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_base_link.STL"/>
    <mesh name="gripper0_left_l_thumb_proximal_1_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link11.STL"/>
    <mesh name="gripper0_left_l_thumb_proximal_1_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link11.STL"/>
    <mesh name="gripper0_left_l_thumb_proximal_2_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link12.STL"/>
    <mesh name="gripper0_left_l_thumb_proximal_2_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link12.STL"/>
    <mesh name="gripper0_left_l_thumb_middle_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link13.STL"/>
    <mesh name="gripper0_left_l_thumb_middle_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link13.STL"/>
    <mesh name="gripper0_left_l_thumb_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link14.STL"/>
    <mesh name="gripper0_left_l_thumb_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link14.STL"/>
    <mesh name="gripper0_left_l_index_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link15.STL"/>
    <mesh name="gripper0_left_l_index_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link15.STL"/>
    <mesh name="gripper0_left_l_index_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link16.STL"/>
    <mesh name="gripper0_left_l_index_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link16.STL"/>
    <mesh name="gripper0_left_l_middle_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link17.STL"/>
    <mesh name="gripper0_left_l_middle_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link17.STL"/>
    <mesh name="gripper0_left_l_middle_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link18.STL"/>
    <mesh name="gripper0_left_l_middle_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link18.STL"/>
    <mesh name="gripper0_left_l_ring_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link19.STL"/>
    <mesh name="gripper0_left_l_ring_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link19.STL"/>
    <mesh name="gripper0_left_l_ring_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link20.STL"/>
    <mesh name="gripper0_left_l_ring_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link20.STL"/>
    <mesh name="gripper0_left_l_pinky_proximal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link21.STL"/>
    <mesh name="gripper0_left_l_pinky_proximal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link21.STL"/>
    <mesh name="gripper0_left_l_pinky_distal_vis" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link22.STL"/>
    <mesh name="gripper0_left_l_pinky_distal_col" content_type="model/stl" file="/work/main/.venv/lib/python3.12/site-packages/robosuite/models/assets/grippers/meshes/inspire_hands/lh_Link22.STL"/>
  </asset>

  <worldbody>
    <geom name="floor" size="3 3 0.125" type="plane" group="1" material="floorplane"/>
    <geom name="wall_leftcorner_visual" size="1.06 1.5 0.01" pos="-1.25 2.25 1.5" quat="0.653281 0.653281 0.270598 0.270598" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="wall_rightcorner_visual" size="1.06 1.5 0.01" pos="-1.25 -2.25 1.5" quat="0.653281 0.653281 -0.270598 -0.270598" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="wall_left_visual" size="1.75 1.5 0.01" pos="1.25 3 1.5" quat="0.707107 0.707107 0 0" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="wall_right_visual" size="1.75 1.5 0.01" pos="1.25 -3 1.5" quat="0.707107 -0.707107 0 0" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="wall_rear_visual" size="1.5 1.5 0.01" pos="-2 0 1.5" quat="0.5 0.5 0.5 0.5" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="wall_front_visual" size="3 1.5 0.01" pos="3 0 1.5" quat="0.5 0.5 -0.5 -0.5" type="box" contype="0" conaffinity="0" group="1" material="walls_mat"/>
    <geom name="robot0_floor" size="1 1 0.02" pos="0 0 -0.97" type="plane" rgba="0 0.5 0 1"/>
    <camera name="frontview" pos="1.6 0 1.45" quat="0.560842 0.430646 0.430646 0.560842"/>
    <camera name="birdview" pos="-0.2 0 3" quat="0.707107 0 0 0.707107"/>
    <camera name="agentview" pos="0.5 0 1.35" quat="0.653098 0.271041 0.271041 0.653098"/>
    <camera name="sideview" pos="-0.0565177 1.27612 1.48796" quat="0.00990507 0.00687796 0.591223 0.806418"/>
    <camera name="robot0_obs_hands" pos="0.3 0 1.535" quat="0.653281 0.270598 0.270598 0.653281"/>
    <camera name="thirdview" pos="0.15 -0.95 1.55" quat="0.814392 0.537247 0.120809 0.183129" fovy="50"/>
    <light pos="1 1 1.5" dir="-0.19245 -0.19245 -0.96225" type="directional" castshadow="false"/>
    <body name="table" pos="0 0 0.975">
      <geom name="table_collision" size="0.4 0.6 0.025" type="box" rgba="0.5 0.5 0 1"/>
      <geom name="table_visual" size="0.4 0.6 0.025" type="box" contype="0" conaffinity="0" group="1" material="table_ceramic"/>
      <geom name="table_leg1_visual" size="0.025 0.4875" pos="0.3 0.5 -0.4875" type="cylinder" contype="0" conaffinity="0" group="1" material="table_legs_metal"/>
      <geom name="table_leg2_visual" size="0.025 0.4875" pos="-0.3 0.5 -0.4875" type="cylinder" contype="0" conaffinity="0" group="1" material="table_legs_metal"/>
      <geom name="table_leg3_visual" size="0.025 0.4875" pos="-0.3 -0.5 -0.4875" type="cylinder" contype="0" conaffinity="0" group="1" material="table_legs_metal"/>
      <geom name="table_leg4_visual" size="0.025 0.4875" pos="0.3 -0.5 -0.4875" type="cylinder" contype="0" conaffinity="0" group="1" material="table_legs_metal"/>
      <site name="table_top" pos="0 0 0.025" size="0.001" rgba="0 0 0 0"/>
    </body>
    <body name="left_eef_target" pos="0 0 -1" mocap="true">
      <geom name="left_eef_target_box" size="0.05 0.05 0.05" type="box" contype="0" conaffinity="0" group="2" rgba="0.898 0.42 0.435 0.5"/>
      <geom name="left_eef_target_sphere" size="0.01" contype="0" conaffinity="0" group="2" rgba="0.898 0.42 0.435 0.8"/>
    </body>
    <body name="right_eef_target" pos="0 0 -1" mocap="true">
      <geom name="right_eef_target_box" size="0.05 0.05 0.05" type="box" contype="0" conaffinity="0" group="2" rgba="0.208 0.314 0.439 0.5"/>
      <geom name="right_eef_target_sphere" size="0.01" contype="0" conaffinity="0" group="2" rgba="0.208 0.314 0.439 0.8"/>
    </body>
    <body name="robot0_base" pos="-0.52 0 0.95">
      <body name="mobilebase0_support">
        <inertial pos="-0.0508888 0.000109183 -0.0455794" quat="0.706855 0.707166 0.0123661 -0.0109307" mass="6.45117" diaginertia="0.0149302 0.0127972 0.00640923"/>
        <site name="mobilebase0_center" pos="0 0 0" size="0.01" group="1" rgba="0 0 0 0"/>
        <body name="manipulator_mount">
          <body name="robot0_whole_body" gravcomp="1">
            <geom name="robot0_g0_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_Purple" mesh="robot0_base"/>
            <geom name="robot0_g0_col" size="0.04 0.04 0.04" pos="0 0 -0.06" type="box" rgba="0 0.5 0 1"/>
            <site name="robot0_pelvis" pos="0 0 0" size="0.06" group="1" rgba="1 0 0 0"/>
            <camera name="robot0_overshoulder" pos="0.15 0 0.6" quat="0.676766 0.204908 -0.204908 -0.676766"/>
            <camera name="robot0_behindhead" pos="-0.1 0 0.9" quat="0.676766 0.204908 -0.204908 -0.676766"/>
            <body name="robot0_torso_waist_yaw" pos="0 0 0.0065" gravcomp="1">
              <inertial pos="-0.010388 -0.00169636 0.0224709" quat="8.03475e-05 0.752953 -6.91813e-06 0.658075" mass="0.37886" diaginertia="0.000387148 0.000354992 0.000193448"/>
              <geom name="robot0_g1_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_torso_waist_yaw"/>
              <site name="robot0_waist" pos="0 0 0" size="0.06" group="1" rgba="1 0 0 0"/>
              <body name="robot0_torso_waist_pitch" pos="0 0 0.055" gravcomp="1">
                <inertial pos="0.00229173 -0.00229364 0.0425378" quat="0.998452 -0.0194486 0.0162447 0.0495079" mass="4.40328" diaginertia="0.00487449 0.00487146 0.00355351"/>
                <geom name="robot0_g2_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_torso_waist_pitch"/>
                <geom name="robot0_g1_col" size="0.04 0.04 0.06" type="box" rgba="0 0.5 0 1"/>
                <body name="robot0_torso_waist_roll" pos="0 0 0.085" gravcomp="1">
                  <inertial pos="-0.00982804 -1.2954e-05 0.160653" quat="0.999997 1.84368e-05 -0.00260593 -4.00255e-05" mass="7.34393" diaginertia="0.0305266 0.0217567 0.0136783"/>
                  <geom name="robot0_g3_vis" pos="0 0 0.15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_torso_waist_roll"/>
                  <geom name="robot0_g2_col" size="0.09 0.09 0.09" pos="0 0 0.15" type="box" rgba="0 0.5 0 1"/>
                  <site name="robot0_chest" pos="0 0 0.2" size="0.06" group="1" rgba="1 0 0 0"/>
                  <body name="robot0_head_yaw" pos="0.001 -0.00022551 0.295" gravcomp="1">
                    <inertial pos="0.000255273 -1.43143e-05 0.0571737" quat="0.698659 0.111628 0.112302 0.697713" mass="0.168425" diaginertia="0.00013241 0.000126266 6.86988e-05"/>
                    <geom name="robot0_g4_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_head_yaw"/>
                    <geom name="robot0_g3_col" size="0.02 0.02 0.02" pos="0 0 -0.03" type="box" rgba="0 0.5 0 1"/>
                    <site name="robot0_neck" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                    <body name="robot0_head_roll" gravcomp="1">
                      <inertial pos="-0.000539717 0.00299723 -0.00194711" quat="0.498775 0.509039 0.50481 0.487104" mass="0.0189574" diaginertia="5.66154e-06 3.71917e-06 3.07146e-06"/>
                      <geom name="robot0_g5_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_head_roll"/>
                      <geom name="robot0_g4_col" size="0.02 0.02 0.02" pos="0 0 -0.1" type="box" rgba="0 0.5 0 1"/>
                      <body name="robot0_head_pitch" pos="0 5.373e-05 0.036" gravcomp="1">
                        <inertial pos="0.0179937 0.000157203 -0.0107884" quat="-0.00317787 0.890883 0.0047882 0.454197" mass="0.315067" diaginertia="0.00129389 0.00105273 0.000852366"/>
                        <geom name="robot0_g6_vis" type="mesh" contype="0" conaffinity="0" group="1" mass="0" material="robot0_Black" mesh="robot0_head_pitch"/>
                        <geom name="robot0_g5_col" size="0.05 0.05 0.05" type="box" rgba="0 0.5 0 1"/>
                        <site name="robot0_head" pos="0 0 0" size="0.06" group="1" rgba="1 0 0 0"/>
                        <camera name="robot0_robotview" pos="0.13 0 0.09" quat="0.676766 0.204908 -0.204908 -0.676766" fovy="50"/>
                      </body>
                    </body>
                  </body>
                  <body name="robot0_right_arm_mount" pos="0 -0.12664 0.21725" quat="0.976303 -0.216409 0 0" gravcomp="1">
                    <site name="robot0_right_center" pos="0 0 0" size="0.01" group="2" rgba="1 0.3 0.3 1"/>
                    <body name="robot0_r_upper_arm_pitch" gravcomp="1">
                      <inertial pos="0.00515735 -0.0587916 0.000122944" quat="0.999675 -0.0254775 -0.000125407 -0.000494276" mass="0.777391" diaginertia="0.00054641 0.000340601 0.00031934"/>
                      <joint name="robot0_r_shoulder_pitch" pos="0 0 0" axis="0 1 0" range="-3 3" armature="0.714286" damping="0.1" frictionloss="0.1"/>
                      <geom name="robot0_g7_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_upper_arm_pitch"/>
                      <geom name="robot0_g6_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                      <site name="robot0_r_shoulder_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                      <body name="robot0_r_upper_arm_roll" pos="0 -0.067 0" quat="0.976303 0.216409 0 0" gravcomp="1">
                        <inertial pos="0.0260059 -0.0238264 -0.0272109" quat="0.906733 -0.298529 0.228698 0.190821" mass="0.0840989" diaginertia="9.66585e-05 8.99068e-05 2.54689e-05"/>
                        <joint name="robot0_r_shoulder_roll" pos="0 0 0" axis="1 0 0" range="-3 0" armature="0.625" damping="0.1" frictionloss="0.1"/>
                        <geom name="robot0_g8_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_upper_arm_roll"/>
                        <geom name="robot0_g7_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                        <body name="robot0_r_upper_arm_yaw" pos="0 -0.039996 -0.057473" gravcomp="1">
                          <inertial pos="0.00017083 -0.00124148 -0.100981" quat="0.712176 -0.02561 0.0250075 0.701088" mass="0.78993" diaginertia="0.000481112 0.000420147 0.000315576"/>
                          <joint name="robot0_r_shoulder_yaw" pos="0 0 0" axis="0 0 1" range="-3 3" armature="0.555556" damping="0.1" frictionloss="0.1"/>
                          <geom name="robot0_g9_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_upper_arm_yaw"/>
                          <geom name="robot0_g8_col" size="0.025 0.025 0.06" pos="0 0 -0.05" type="box" rgba="0 0.5 0 1"/>
                          <site name="robot0_r_collar_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                          <body name="robot0_r_lower_arm_pitch" pos="0 1.28859e-05 -0.18853" gravcomp="1">
                            <inertial pos="2.54538e-07 -0.0196908 -0.0210929" quat="0.675237 0.209883 -0.209892 0.67524" mass="0.0553958" diaginertia="2.92256e-05 2.63267e-05 1.3293e-05"/>
                            <joint name="robot0_r_elbow_pitch" pos="0 0 0" axis="0 1 0" range="-3 0" armature="0.5" damping="0.1" frictionloss="0.1"/>
                            <geom name="robot0_g10_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_lower_arm_pitch"/>
                            <geom name="robot0_g9_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                            <site name="robot0_r_elbow_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                            <body name="robot0_r_hand_yaw" pos="0 0 -0.0405" gravcomp="1">
                              <inertial pos="0.000158044 -0.000478822 -0.0559415" quat="0.999772 0.019131 0.00724385 -0.00608553" mass="0.606076" diaginertia="0.000748132 0.000708413 0.000280748"/>
                              <joint name="robot0_r_wrist_yaw" pos="0 0 0" axis="0 0 1" range="-3 3" armature="0.454545" damping="0.1" frictionloss="0.1"/>
                              <geom name="robot0_g11_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_hand_yaw"/>
                              <geom name="robot0_g10_col" size="0.03 0.03 0.085" pos="0 0 -0.1" type="box" rgba="0 0.5 0 1"/>
                              <body name="robot0_r_hand_roll" pos="0 1.3775e-05 -0.20153" gravcomp="1">
                                <inertial pos="1.5545e-08 0.00044846 4.1938e-08" quat="0 0.707105 0 0.707108" mass="0.0054473" diaginertia="3.6036e-07 3.5527e-07 7.344e-08"/>
                                <joint name="robot0_r_wrist_roll" pos="0 0 0" axis="1 0 0" range="-1.5 1.5" armature="0.416667" damping="0.1" frictionloss="0.1"/>
                                <geom name="robot0_g12_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_hand_roll"/>
                                <body name="robot0_r_hand_pitch" gravcomp="1">
                                  <inertial pos="0.0060733 0.0018907 -0.084578" quat="0.647336 -0.27161 -0.257721 0.6639" mass="0.53221" diaginertia="0.000319947 0.000196296 0.000182477"/>
                                  <joint name="robot0_r_wrist_pitch" pos="0 0 0" axis="0 1 0" range="-1.5 1.5" armature="0.384615" damping="0.1" frictionloss="0.1"/>
                                  <site name="robot0_r_wrist_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                                  <body name="robot0_right_eef" quat="-0.707107 0 0 0.707107" gravcomp="1">
                                    <camera name="robot0_eye_in_right_hand" pos="-0.05 0.15 0" quat="0.965926 -0.258819 0 0" fovy="75"/>
                                    <body name="robot0_right_mount" quat="0 0 1 0" gravcomp="1"/>
                                    <body name="robot0_right_hand_eef" gravcomp="1"/>
                                    <body name="gripper0_right_right_hand" quat="0.707107 0.707107 0 0" gravcomp="1">
                                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                                      <site name="gripper0_right_ft_frame" pos="0 0 0" size="0.01" group="1" rgba="1 0 0 0"/>
                                      <body name="gripper0_right_eef" quat="0.707107 0 -0.707107 0" gravcomp="1">
                                        <site name="gripper0_right_grip_site" pos="0 0 0" size="0.01" group="2" rgba="1 1 0 1"/>
                                        <site name="gripper0_right_ee_x" pos="0.1 0 0" quat="0.707105 0 0.707108 0" size="0.005 0.1" group="1" type="cylinder" rgba="1 0 0 0"/>
                                        <site name="gripper0_right_ee_y" pos="0 0.1 0" quat="0.707105 0.707108 0 0" size="0.005 0.1" group="1" type="cylinder" rgba="0 1 0 0"/>
                                        <site name="gripper0_right_ee_z" pos="0 0 0.1" size="0.005 0.1" group="1" type="cylinder" rgba="0 0 1 0"/>
                                        <site name="gripper0_right_grip_site_cylinder" pos="0 0 0" quat="-0.5 -0.5 -0.5 0.5" size="0.005 0.5" group="1" type="cylinder" rgba="0 1 0 0.3"/>
                                      </body>
                                      <body name="gripper0_right_r_palm" gravcomp="1">
                                        <geom name="gripper0_right_r_palm_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_base_material" mesh="gripper0_right_r_palm_vis"/>
                                        <geom name="gripper0_right_r_palm_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_palm_col"/>
                                        <body name="gripper0_right_r_thumb" gravcomp="1">
                                          <body name="gripper0_right_r_thumb_proximal_1" pos="-0.01496 -0.0375 -0.02045" quat="0.5 0.5 -0.5 0.5" gravcomp="1">
                                            <joint name="gripper0_right_joint_r_thumb_proximal_1" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.3" damping="1"/>
                                            <geom name="gripper0_right_r_thumb_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_thumb_material" mesh="gripper0_right_r_thumb_proximal_1_vis"/>
                                            <geom name="gripper0_right_r_thumb_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_thumb_proximal_1_col"/>
                                            <body name="gripper0_right_r_thumb_proximal_2" pos="-0.0088099 0.010892 -0.00925" quat="0.1 0.1 0.7 0.7" gravcomp="1">
                                              <joint name="gripper0_right_joint_r_thumb_proximal_2" pos="0 0 0" axis="0 0 1" limited="true" range="0 0.68" damping="1"/>
                                              <geom name="gripper0_right_r_thumb_proximal_2_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_thumb_material" mesh="gripper0_right_r_thumb_proximal_2_vis"/>
                                              <geom name="gripper0_right_r_thumb_proximal_2_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_thumb_proximal_2_col"/>
                                              <site name="gripper0_right_site_r_thumb_proximal_2" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                              <body name="gripper0_right_r_thumb_middle" pos="0.04407 0.034553 -0.0008" gravcomp="1">
                                                <joint name="gripper0_right_joint_r_thumb_middle" pos="0 0 0" axis="0 0 1" limited="true" range="0 0.68" damping="1"/>
                                                <geom name="gripper0_right_r_thumb_middle_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_thumb_material" mesh="gripper0_right_r_thumb_middle_vis"/>
                                                <geom name="gripper0_right_r_thumb_middle_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_thumb_middle_col"/>
                                                <site name="gripper0_right_site_r_thumb_middle" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                                <body name="gripper0_right_r_thumb_distal" pos="0.020248 0.010156 -0.0012" gravcomp="1">
                                                  <joint name="gripper0_right_joint_r_thumb_distal" pos="0 0 0" axis="0 0 1" limited="true" range="0 0.77" damping="1"/>
                                                  <geom name="gripper0_right_r_thumb_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_thumb_distal_material" mesh="gripper0_right_r_thumb_distal_vis"/>
                                                  <geom name="gripper0_right_r_thumb_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_thumb_distal_col"/>
                                                  <site name="gripper0_right_site_r_thumb_distal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_right_r_index" gravcomp="1">
                                          <body name="gripper0_right_r_index_proximal" pos="0.0022853 -0.10493 -0.032268" quat="0.01745 -0.999848 0 0" gravcomp="1">
                                            <joint name="gripper0_right_joint_r_index_proximal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_right_r_index_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_index_material" mesh="gripper0_right_r_index_proximal_vis"/>
                                            <geom name="gripper0_right_r_index_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_index_proximal_col"/>
                                            <site name="gripper0_right_site_r_index_proximal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            <body name="gripper0_right_r_index_distal" pos="-0.0026138 0.032026 -0.001" gravcomp="1">
                                              <joint name="gripper0_right_joint_r_index_distal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.82" damping="1"/>
                                              <geom name="gripper0_right_r_index_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_index_material" mesh="gripper0_right_r_index_distal_vis"/>
                                              <geom name="gripper0_right_r_index_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_index_distal_col"/>
                                              <site name="gripper0_right_site_r_index_distal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_right_r_middle" gravcomp="1">
                                          <body name="gripper0_right_r_middle_proximal" pos="0.0022853 -0.1055 -0.01295" quat="0 -1 0 0" gravcomp="1">
                                            <joint name="gripper0_right_joint_r_middle_proximal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_right_r_middle_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_middle_material" mesh="gripper0_right_r_middle_proximal_vis"/>
                                            <geom name="gripper0_right_r_middle_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_middle_proximal_col"/>
                                            <site name="gripper0_right_site_r_middle_proximal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            <body name="gripper0_right_r_middle_distal" pos="-0.0024229 0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_right_joint_r_middle_distal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.82" damping="1"/>
                                              <geom name="gripper0_right_r_middle_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_middle_material" mesh="gripper0_right_r_middle_distal_vis"/>
                                              <geom name="gripper0_right_r_middle_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_middle_distal_col"/>
                                              <site name="gripper0_right_site_r_middle_distal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_right_r_ring" gravcomp="1">
                                          <body name="gripper0_right_r_ring_proximal" pos="0.0022853 -0.10531 0.0062872" quat="0.0261899 0.999657 0 0" gravcomp="1">
                                            <joint name="gripper0_right_joint_r_ring_proximal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_right_r_ring_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_ring_material" mesh="gripper0_right_r_ring_proximal_vis"/>
                                            <geom name="gripper0_right_r_ring_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_ring_proximal_col"/>
                                            <site name="gripper0_right_site_r_ring_proximal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            <body name="gripper0_right_r_ring_distal" pos="-0.0024229 0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_right_joint_r_ring_distal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.75" damping="1"/>
                                              <geom name="gripper0_right_r_ring_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_ring_material" mesh="gripper0_right_r_ring_distal_vis"/>
                                              <geom name="gripper0_right_r_ring_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_ring_distal_col"/>
                                              <site name="gripper0_right_site_r_ring_distal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_right_r_pinky" gravcomp="1">
                                          <body name="gripper0_right_r_pinky_proximal" pos="0.0022853 -0.10411 0.025488" quat="0.05232 0.99863 0 0" gravcomp="1">
                                            <joint name="gripper0_right_joint_r_pinky_proximal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_right_r_pinky_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_pinky_material" mesh="gripper0_right_r_pinky_proximal_vis"/>
                                            <geom name="gripper0_right_r_pinky_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_pinky_proximal_col"/>
                                            <site name="gripper0_right_site_r_pinky_proximal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            <body name="gripper0_right_r_pinky_distal" pos="-0.0024229 0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_right_joint_r_pinky_distal" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.87" damping="1"/>
                                              <geom name="gripper0_right_r_pinky_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_right_r_pinky_material" mesh="gripper0_right_r_pinky_distal_vis"/>
                                              <geom name="gripper0_right_r_pinky_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_right_r_pinky_distal_col"/>
                                              <site name="gripper0_right_site_r_pinky_distal" pos="0 0 0" size="0.01" material="gripper0_right_site_right_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                  <body name="robot0_left_arm_mount" pos="0 0.12661 0.21727" quat="0.976289 0.216473 0 0" gravcomp="1">
                    <site name="robot0_left_center" pos="0 0 0" size="0.01" group="2" rgba="1 0.3 0.3 1"/>
                    <body name="robot0_l_upper_arm_pitch" gravcomp="1">
                      <inertial pos="0.00515733 0.0588337 0.000122944" quat="0.999793 0.0203364 -0.000117253 0.0011083" mass="0.777394" diaginertia="0.000546411 0.000340581 0.000319359"/>
                      <joint name="robot0_l_shoulder_pitch" pos="0 0 0" axis="0 1 0" range="-3 3" armature="0.357143" damping="0.1" frictionloss="0.1"/>
                      <geom name="robot0_g13_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_upper_arm_pitch"/>
                      <geom name="robot0_g11_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                      <site name="robot0_l_shoulder_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                      <body name="robot0_l_upper_arm_roll" pos="0 0.067 0" quat="0.976289 -0.216473 0 0" gravcomp="1">
                        <inertial pos="0.0260055 0.0238305 -0.0272078" quat="0.906707 0.298574 0.228734 -0.190834" mass="0.084111" diaginertia="9.66711e-05 8.99184e-05 2.54726e-05"/>
                        <joint name="robot0_l_shoulder_roll" pos="0 0 0" axis="1 0 0" range="0 3" armature="0.333333" damping="0.1" frictionloss="0.1"/>
                        <geom name="robot0_g14_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_upper_arm_roll"/>
                        <geom name="robot0_g12_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                        <body name="robot0_l_upper_arm_yaw" pos="0 0.040004 -0.057502" gravcomp="1">
                          <inertial pos="-4.12427e-05 0.00135031 -0.101007" quat="0.706543 0.0248514 -0.0268343 0.706724" mass="0.78993" diaginertia="0.000480863 0.000420363 0.000315608"/>
                          <joint name="robot0_l_shoulder_yaw" pos="0 0 0" axis="0 0 1" range="-3 3" armature="0.3125" damping="0.1" frictionloss="0.1"/>
                          <geom name="robot0_g15_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_upper_arm_yaw"/>
                          <geom name="robot0_g13_col" size="0.025 0.025 0.06" pos="0 0 -0.05" type="box" rgba="0 0.5 0 1"/>
                          <site name="robot0_l_collar_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                          <body name="robot0_l_lower_arm_pitch" pos="0 1.28869e-05 -0.188546" gravcomp="1">
                            <inertial pos="2.60519e-07 0.0196937 -0.0210902" quat="0.675254 -0.209845 0.209837 0.675252" mass="0.0553958" diaginertia="2.92256e-05 2.63267e-05 1.3293e-05"/>
                            <joint name="robot0_l_elbow_pitch" pos="0 0 0" axis="0 1 0" range="-3 0" armature="0.294118" damping="0.1" frictionloss="0.1"/>
                            <geom name="robot0_g16_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_lower_arm_pitch"/>
                            <geom name="robot0_g14_col" size="0.02 0.02 0.02" type="box" rgba="0 0.5 0 1"/>
                            <site name="robot0_l_elbow_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                            <body name="robot0_l_hand_yaw" pos="0 0 -0.0405043" gravcomp="1">
                              <inertial pos="-4.20996e-05 0.000336116 -0.0559829" quat="0.999784 -0.0189715 -0.00676208 0.00509819" mass="0.606076" diaginertia="0.000747266 0.000709257 0.000280769"/>
                              <joint name="robot0_l_wrist_yaw" pos="0 0 0" axis="0 0 1" range="-3 3" armature="0.277778" damping="0.1" frictionloss="0.1"/>
                              <geom name="robot0_g17_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_hand_yaw"/>
                              <geom name="robot0_g15_col" size="0.03 0.03 0.085" pos="0 0 -0.1" type="box" rgba="0 0.5 0 1"/>
                              <body name="robot0_l_hand_roll" pos="0 1.3775e-05 -0.20155" gravcomp="1">
                                <inertial pos="-1.5483e-08 -0.00044846 -1.9394e-08" quat="0 0.7071 0 0.707114" mass="0.0054473" diaginertia="3.6036e-07 3.5527e-07 7.344e-08"/>
                                <joint name="robot0_l_wrist_roll" pos="0 0 0" axis="1 0 0" range="-1.5 1.5" armature="0.263158" damping="0.1" frictionloss="0.1"/>
                                <geom name="robot0_g18_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_hand_roll"/>
                                <body name="robot0_l_hand_pitch" gravcomp="1">
                                  <inertial pos="0.0071289 -0.0026192 -0.078567" quat="0.298548 0.646339 0.631172 0.307795" mass="0.5239" diaginertia="0.000345825 0.000211684 0.000195941"/>
                                  <joint name="robot0_l_wrist_pitch" pos="0 0 0" axis="0 1 0" range="-1.5 1.5" armature="0.25" damping="0.1" frictionloss="0.1"/>
                                  <site name="robot0_l_wrist_site" pos="0 0 0" size="0.03" group="1" rgba="1 0 0 0"/>
                                  <body name="robot0_left_eef" quat="0.707107 0 0 0.707107" gravcomp="1">
                                    <site name="robot0_left_eef_site" pos="0 0 0" size="0.01" group="2" rgba="1 0.3 0.3 1"/>
                                    <camera name="robot0_eye_in_left_hand" pos="-0.05 -0.15 0" quat="0 0 -0.258819 0.965926" fovy="75"/>
                                    <body name="robot0_left_mount" quat="0 0 1 0" gravcomp="1"/>
                                    <body name="robot0_left_hand_eefd" gravcomp="1"/>
                                    <body name="gripper0_left_left_hand" quat="0.707107 0.707107 0 0" gravcomp="1">
                                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                                      <site name="gripper0_left_ft_frame" pos="0 0 0" size="0.01" group="1" rgba="1 0 0 0"/>
                                      <body name="gripper0_left_eef" quat="0.707107 0 -0.707107 0" gravcomp="1">
                                        <site name="gripper0_left_grip_site" pos="0 0 0" size="0.01" group="2" rgba="1 1 0 1"/>
                                        <site name="gripper0_left_ee_x" pos="0.1 0 0" quat="0.707105 0 0.707108 0" size="0.005 0.1" group="1" type="cylinder" rgba="1 0 0 0"/>
                                        <site name="gripper0_left_ee_y" pos="0 0.1 0" quat="0.707105 0.707108 0 0" size="0.005 0.1" group="1" type="cylinder" rgba="0 1 0 0"/>
                                        <site name="gripper0_left_ee_z" pos="0 0 0.1" size="0.005 0.1" group="1" type="cylinder" rgba="0 0 1 0"/>
                                        <site name="gripper0_left_grip_site_cylinder" pos="0 0 0" quat="-0.5 -0.5 -0.5 0.5" size="0.005 0.5" group="1" type="cylinder" rgba="0 1 0 0.3"/>
                                      </body>
                                      <body name="gripper0_left_l_palm" gravcomp="1">
                                        <geom name="gripper0_left_l_palm_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_base_material" mesh="gripper0_left_l_palm_vis"/>
                                        <geom name="gripper0_left_l_palm_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_palm_col"/>
                                        <body name="gripper0_left_l_thumb" gravcomp="1">
                                          <body name="gripper0_left_l_thumb_proximal_1" pos="-0.01496 -0.0375 0.02045" quat="0.5 0.5 -0.5 0.5" gravcomp="1">
                                            <joint name="gripper0_left_joint_l_thumb_proximal_1" pos="0 0 0" axis="0 0 1" limited="true" range="0 1.3" damping="1"/>
                                            <geom name="gripper0_left_l_thumb_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_thumb_material" mesh="gripper0_left_l_thumb_proximal_1_vis"/>
                                            <geom name="gripper0_left_l_thumb_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_thumb_proximal_1_col"/>
                                            <body name="gripper0_left_l_thumb_proximal_2" pos="0.0099867 0.0098242 -0.0089" quat="0.70456 -0.70456 -0.0599625 0.0599625" gravcomp="1">
                                              <joint name="gripper0_left_joint_l_thumb_proximal_2" pos="0 0 0" axis="0 0 -1" limited="true" range="0 0.68" damping="1"/>
                                              <geom name="gripper0_left_l_thumb_proximal_2_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_thumb_material" mesh="gripper0_left_l_thumb_proximal_2_vis"/>
                                              <geom name="gripper0_left_l_thumb_proximal_2_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_thumb_proximal_2_col"/>
                                              <site name="gripper0_left_site_l_thumb_proximal_2" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                              <body name="gripper0_left_l_thumb_middle" pos="0.04407 -0.034553 -0.0008" gravcomp="1">
                                                <joint name="gripper0_left_joint_l_thumb_middle" pos="0 0 0" axis="0 0 -1" limited="true" range="0 0.68" damping="1"/>
                                                <geom name="gripper0_left_l_thumb_middle_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_thumb_material" mesh="gripper0_left_l_thumb_middle_vis"/>
                                                <geom name="gripper0_left_l_thumb_middle_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_thumb_middle_col"/>
                                                <site name="gripper0_left_site_l_thumb_middle" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                                <body name="gripper0_left_l_thumb_distal" pos="0.020248 -0.010156 -0.0012" gravcomp="1">
                                                  <joint name="gripper0_left_joint_l_thumb_distal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 0.77" damping="1"/>
                                                  <geom name="gripper0_left_l_thumb_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_thumb_distal_material" mesh="gripper0_left_l_thumb_distal_vis"/>
                                                  <geom name="gripper0_left_l_thumb_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_thumb_distal_col"/>
                                                  <site name="gripper0_left_site_l_thumb_distal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_left_l_index" gravcomp="1">
                                          <body name="gripper0_left_l_index_proximal" pos="0.0022853 -0.10493 0.032268" quat="0.999848 -0.01745 0 0" gravcomp="1">
                                            <joint name="gripper0_left_joint_l_index_proximal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_left_l_index_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_index_material" mesh="gripper0_left_l_index_proximal_vis"/>
                                            <geom name="gripper0_left_l_index_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_index_proximal_col"/>
                                            <site name="gripper0_left_site_l_index_proximal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            <body name="gripper0_left_l_index_distal" pos="-0.0024229 -0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_left_joint_l_index_distal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.82" damping="1"/>
                                              <geom name="gripper0_left_l_index_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_index_material" mesh="gripper0_left_l_index_distal_vis"/>
                                              <geom name="gripper0_left_l_index_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_index_distal_col"/>
                                              <site name="gripper0_left_site_l_index_distal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_left_l_middle" gravcomp="1">
                                          <body name="gripper0_left_l_middle_proximal" pos="0.0022853 -0.1055 0.01295" gravcomp="1">
                                            <joint name="gripper0_left_joint_l_middle_proximal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_left_l_middle_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_middle_material" mesh="gripper0_left_l_middle_proximal_vis"/>
                                            <geom name="gripper0_left_l_middle_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_middle_proximal_col"/>
                                            <site name="gripper0_left_site_l_middle_proximal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            <body name="gripper0_left_l_middle_distal" pos="-0.0024229 -0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_left_joint_l_middle_distal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.82" damping="1"/>
                                              <geom name="gripper0_left_l_middle_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_middle_material" mesh="gripper0_left_l_middle_distal_vis"/>
                                              <geom name="gripper0_left_l_middle_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_middle_distal_col"/>
                                              <site name="gripper0_left_site_l_middle_distal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_left_l_ring" gravcomp="1">
                                          <body name="gripper0_left_l_ring_proximal" pos="0.0022853 -0.10531 -0.0062872" quat="0.999657 0.0261799 0 0" gravcomp="1">
                                            <joint name="gripper0_left_joint_l_ring_proximal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_left_l_ring_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_ring_material" mesh="gripper0_left_l_ring_proximal_vis"/>
                                            <geom name="gripper0_left_l_ring_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_ring_proximal_col"/>
                                            <site name="gripper0_left_site_l_ring_proximal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            <body name="gripper0_left_l_ring_distal" pos="-0.0024229 -0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_left_joint_l_ring_distal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.75" damping="1"/>
                                              <geom name="gripper0_left_l_ring_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_ring_material" mesh="gripper0_left_l_ring_distal_vis"/>
                                              <geom name="gripper0_left_l_ring_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_ring_distal_col"/>
                                              <site name="gripper0_left_site_l_ring_distal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                        <body name="gripper0_left_l_pinky" gravcomp="1">
                                          <body name="gripper0_left_l_pinky_proximal" pos="0.0022853 -0.10411 -0.025488" quat="0.998629 0.05234 0 0" gravcomp="1">
                                            <joint name="gripper0_left_joint_l_pinky_proximal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.62" damping="1"/>
                                            <geom name="gripper0_left_l_pinky_proximal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_pinky_material" mesh="gripper0_left_l_pinky_proximal_vis"/>
                                            <geom name="gripper0_left_l_pinky_proximal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_pinky_proximal_col"/>
                                            <site name="gripper0_left_site_l_pinky_proximal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            <body name="gripper0_left_l_pinky_distal" pos="-0.0024229 -0.032041 -0.001" gravcomp="1">
                                              <joint name="gripper0_left_joint_l_pinky_distal" pos="0 0 0" axis="0 0 -1" limited="true" range="0 1.87" damping="1"/>
                                              <geom name="gripper0_left_l_pinky_distal_vis" type="mesh" contype="0" conaffinity="0" group="1" material="gripper0_left_l_pinky_material" mesh="gripper0_left_l_pinky_distal_vis"/>
                                              <geom name="gripper0_left_l_pinky_distal_col" type="mesh" mass="0.1" rgba="0 0 0.5 1" mesh="gripper0_left_l_pinky_distal_col"/>
                                              <site name="gripper0_left_site_l_pinky_distal" pos="0 0 0" size="0.01" material="gripper0_left_site_left_hand"/>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="robot0_lower_body" gravcomp="1">
              <body name="robot0_l_thigh_roll" pos="-0.047999 0.105 -0.057493" gravcomp="1">
                <inertial pos="0.04163 3.4568e-05 -0.0021382" quat="0.575529 0.581908 -0.40597 0.406619" mass="1.1437" diaginertia="0.00117548 0.00100413 0.000943892"/>
                <geom name="robot0_g19_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_thigh_roll"/>
                <geom name="robot0_g16_col" size="0.04 0.04 0.04" pos="-0.046 0 0" type="box" rgba="0 0.5 0 1"/>
                <body name="robot0_l_thigh_yaw" pos="0.048 0 -0.030499" gravcomp="1">
                  <inertial pos="0.00018348 0.046462 -0.10389" quat="0.704251 -0.0226446 -0.0453749 0.708138" mass="3.9888" diaginertia="0.0163385 0.0100158 0.00924336"/>
                  <geom name="robot0_g20_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_thigh_yaw"/>
                  <geom name="robot0_g17_col" size="0.04 0.04 0.04" pos="0 0 0.01" type="box" rgba="0 0.5 0 1"/>
                  <body name="robot0_l_thigh_pitch" pos="0 0 -0.11" gravcomp="1">
                    <inertial pos="0.0028493 -0.021688 -0.090886" quat="0.707411 -0.0125435 -0.0111264 0.706604" mass="6.369" diaginertia="0.0532352 0.0425096 0.0134363"/>
                    <geom name="robot0_g21_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_thigh_pitch"/>
                    <geom name="robot0_g18_col" size="0.04 0.04 0.175" pos="0 0 -0.15" type="box" rgba="0 0.5 0 1"/>
                    <body name="robot0_l_shank_pitch" pos="0 2.4606e-05 -0.36" gravcomp="1">
                      <inertial pos="0.0024312 -2.9945e-05 -0.11554" quat="0.692137 0.00134576 0.00140217 0.721764" mass="2.1895" diaginertia="0.0162703 0.016117 0.00113627"/>
                      <geom name="robot0_g22_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_shank_pitch"/>
                      <geom name="robot0_g19_col" size="0.04 0.04 0.1" pos="0 0 -0.15" type="box" rgba="0 0.5 0 1"/>
                      <body name="robot0_l_foot_pitch" pos="0 2.3239e-05 -0.34" gravcomp="1">
                        <inertial pos="1.748e-11 4.3804e-11 0" quat="1 3.42295e-05 -6.07362e-06 -2.07897e-10" mass="0.080335" diaginertia="5.1022e-06 4.3976e-06 4.188e-06"/>
                        <geom name="robot0_g23_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_l_foot_pitch"/>
                        <geom name="robot0_g20_col" size="0.015 0.015 0.015" pos="0 0 0.01" type="box" rgba="0 0.5 0 1"/>
                        <body name="robot0_l_foot_roll" gravcomp="1">
                          <inertial pos="0.039446 0.00035757 -0.038101" quat="-0.00087198 0.709539 -0.00177594 0.704664" mass="0.584" diaginertia="0.00271032 0.0024027 0.000369145"/>
                          <geom name="robot0_g24_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_Black" mesh="robot0_l_foot_roll"/>
                          <geom name="robot0_l_foot_1" size="0.015 0.015 0.12" pos="0.05 0.02 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <geom name="robot0_l_foot_2" size="0.015 0.015 0.12" pos="0.05 -0.02 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <geom name="robot0_geom_left_A1_col" size="0.03 0.08 0.12" pos="0.05 0 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <body name="robot0_left_foot" pos="0 0 -0.076" gravcomp="1"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
              <body name="robot0_r_thigh_roll" pos="-0.047999 -0.105 -0.057508" gravcomp="1">
                <inertial pos="0.0416295 3.45678e-05 -0.00213824" quat="0.57555 0.581927 -0.405942 0.406589" mass="1.14367" diaginertia="0.00117548 0.00100417 0.000943891"/>
                <geom name="robot0_g25_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_thigh_roll"/>
                <geom name="robot0_g21_col" size="0.04 0.04 0.04" pos="-0.046 0 0" type="box" rgba="0 0.5 0 1"/>
                <body name="robot0_r_thigh_yaw" pos="0.048 0 -0.030499" gravcomp="1">
                  <inertial pos="-0.00159762 -0.0464482 -0.103899" quat="0.709186 -0.0420808 -0.0194028 0.703497" mass="3.98882" diaginertia="0.0163388 0.0100142 0.00924469"/>
                  <geom name="robot0_g26_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_thigh_yaw"/>
                  <geom name="robot0_g22_col" size="0.04 0.04 0.04" pos="0 0 0.01" type="box" rgba="0 0.5 0 1"/>
                  <body name="robot0_r_thigh_pitch" pos="0 0 -0.11" gravcomp="1">
                    <inertial pos="0.002842 0.0217009 -0.0919987" quat="0.706586 -0.0113774 -0.0126258 0.707423" mass="6.36895" diaginertia="0.0532349 0.0424818 0.0134641"/>
                    <geom name="robot0_g27_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_thigh_pitch"/>
                    <geom name="robot0_g23_col" size="0.04 0.04 0.175" pos="0 0 -0.15" type="box" rgba="0 0.5 0 1"/>
                    <body name="robot0_r_shank_pitch" pos="0 2.4606e-05 -0.36" gravcomp="1">
                      <inertial pos="0.00236658 4.56188e-05 -0.115532" quat="0.71872 0.00154106 0.00120241 0.695296" mass="2.18947" diaginertia="0.0162708 0.0161183 0.00113536"/>
                      <geom name="robot0_g28_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_shank_pitch"/>
                      <geom name="robot0_g24_col" size="0.04 0.04 0.1" pos="0 0 -0.15" type="box" rgba="0 0.5 0 1"/>
                      <body name="robot0_r_foot_pitch" pos="0 2.3239e-05 -0.34" gravcomp="1">
                        <inertial pos="1.75705e-11 4.40342e-11 0" quat="1 3.42336e-05 -6.07409e-06 -2.07938e-10" mass="0.0799219" diaginertia="5.11122e-06 4.40004e-06 4.17954e-06"/>
                        <geom name="robot0_g29_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_LightGrey" mesh="robot0_r_foot_pitch"/>
                        <geom name="robot0_g25_col" size="0.015 0.015 0.015" pos="0 0 0.01" type="box" rgba="0 0.5 0 1"/>
                        <body name="robot0_r_foot_roll" gravcomp="1">
                          <inertial pos="0.043909 -0.00032475 -0.039419" quat="0.000727105 0.710094 0.00155959 0.704104" mass="0.58089" diaginertia="0.00280098 0.0024886 0.000368482"/>
                          <geom name="robot0_g30_vis" type="mesh" contype="0" conaffinity="0" group="1" density="0" material="robot0_Black" mesh="robot0_r_foot_roll"/>
                          <geom name="robot0_r_foot_1" size="0.015 0.015 0.12" pos="0.05 0.02 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <geom name="robot0_r_foot_2" size="0.015 0.015 0.12" pos="0.05 -0.02 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <geom name="robot0_geom_right_A1_col" size="0.03 0.08 0.12" pos="0.05 0 -0.035" quat="0.707105 0 0.707108 0" type="box" rgba="0 0.5 0 1"/>
                          <body name="robot0_right_foot" pos="0 0 -0.076" gravcomp="1"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="cabinet">
      <geom name="cabinet_top" size="0.11 0.15 0.006" pos="0 0 0.174" type="box" rgba="0.82 0.78 0.7 1"/>
      <geom name="cabinet_base" size="0.11 0.15 0.006" pos="0 0 0.006" type="box" rgba="0.82 0.78 0.7 1"/>
      <geom name="cabinet_back" size="0.006 0.15 0.09" pos="-0.104 0 0.09" type="box" rgba="0.82 0.78 0.7 1"/>
      <geom name="cabinet_right" size="0.11 0.006 0.09" pos="0 -0.144 0.09" type="box" rgba="0.82 0.78 0.7 1"/>
      <geom name="cabinet_left" size="0.11 0.006 0.09" pos="0 0.144 0.09" type="box" rgba="0.82 0.78 0.7 1"/>
      <body name="cabinet_drawer" pos="0.006 0 0.09">
        <joint name="cabinet_drawer_slide" pos="0 0 0" axis="1 0 0" type="slide" solreflimit="0.005" range="0 0.198" armature="0.05" damping="25" frictionloss="1"/>
        <geom name="cabinet_drawer_front" size="0.006 0.138 0.078" pos="0.095 0 0" type="box" rgba="0.55 0.38 0.22 1"/>
        <geom name="cabinet_drawer_rear" size="0.006 0.135 0.075" pos="-0.095 0 0" type="box" rgba="0.55 0.38 0.22 1"/>
        <geom name="cabinet_drawer_floor" size="0.101 0.135 0.003" pos="0 0 -0.072" type="box" rgba="0.55 0.38 0.22 1"/>
        <geom name="cabinet_drawer_right" size="0.101 0.003 0.075" pos="0 -0.132 0" type="box" rgba="0.55 0.38 0.22 1"/>
        <geom name="cabinet_drawer_left" size="0.101 0.003 0.075" pos="0 0.132 0" type="box" rgba="0.55 0.38 0.22 1"/>
        <geom name="cabinet_drawer_handle" size="0.008 0.05" pos="0.121 0 0" quat="0.707107 0.707107 0 0" type="capsule" rgba="0.15 0.15 0.15 1"/>
        <geom name="cabinet_drawer_mass" size="0.01 0.01 0.01" type="box" contype="0" conaffinity="0" group="3" mass="0" rgba="0 0 0 0"/>
        <site name="cabinet_drawer_front" pos="0.101 0 0" group="3"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude name="robot0_upper_lower_body" body1="robot0_torso_waist_yaw" body2="robot0_lower_body"/>
    <exclude name="robot0_torso_head_1" body1="robot0_torso_waist_roll" body2="robot0_head_yaw"/>
    <exclude name="robot0_torso_head_2" body1="robot0_torso_waist_roll" body2="robot0_head_roll"/>
    <exclude name="robot0_torso_head_3" body1="robot0_torso_waist_roll" body2="robot0_head_pitch"/>
    <exclude name="robot0_head_1" body1="robot0_head_yaw" body2="robot0_head_roll"/>
    <exclude name="robot0_head_2" body1="robot0_head_yaw" body2="robot0_head_pitch"/>
    <exclude body1="robot0_r_lower_arm_pitch" body2="gripper0_right_right_hand"/>
    <exclude body1="robot0_r_lower_arm_pitch" body2="gripper0_right_r_palm"/>
    <exclude body1="robot0_r_hand_yaw" body2="gripper0_right_right_hand"/>
    <exclude body1="robot0_r_hand_yaw" body2="gripper0_right_r_palm"/>
    <exclude body1="robot0_r_hand_roll" body2="gripper0_right_right_hand"/>
    <exclude body1="robot0_r_hand_roll" body2="gripper0_right_r_palm"/>
    <exclude body1="robot0_r_hand_pitch" body2="gripper0_right_right_hand"/>
    <exclude body1="robot0_r_hand_pitch" body2="gripper0_right_r_palm"/>
    <exclude name="gripper0_right_exclude_rh_palm_thumb_proximal_1" body1="gripper0_right_r_palm" body2="gripper0_right_r_thumb_proximal_1"/>
    <exclude name="gripper0_right_exclude_rh_palm_thumb_proximal_2" body1="gripper0_right_r_palm" body2="gripper0_right_r_thumb_proximal_2"/>
    <exclude name="gripper0_right_exclude_rh_palm_thumb_middle_2" body1="gripper0_right_r_palm" body2="gripper0_right_r_thumb_middle"/>
    <exclude name="gripper0_right_exclude_rh_palm_index_proximal" body1="gripper0_right_r_palm" body2="gripper0_right_r_index_proximal"/>
    <exclude name="gripper0_right_exclude_rh_palm_middle_proximal" body1="gripper0_right_r_palm" body2="gripper0_right_r_middle_proximal"/>
    <exclude name="gripper0_right_exclude_rh_palm_ring_proximal" body1="gripper0_right_r_palm" body2="gripper0_right_r_ring_proximal"/>
    <exclude name="gripper0_right_exclude_rh_palm_pinky_proximal" body1="gripper0_right_r_palm" body2="gripper0_right_r_pinky_proximal"/>
    <exclude name="gripper0_right_exclude_rh_palm_thumb_proximal_1_proximal_2" body1="gripper0_right_r_thumb_proximal_1" body2="gripper0_right_r_thumb_proximal_2"/>
    <exclude name="gripper0_right_exclude_rh_thumb_proximal_2_middle" body1="gripper0_right_r_thumb_proximal_2" body2="gripper0_right_r_thumb_middle"/>
    <exclude name="gripper0_right_exclude_rh_thumb_middle_distal" body1="gripper0_right_r_thumb_middle" body2="gripper0_right_r_thumb_distal"/>
    <exclude body1="robot0_l_lower_arm_pitch" body2="gripper0_left_left_hand"/>
    <exclude body1="robot0_l_lower_arm_pitch" body2="gripper0_left_l_palm"/>
    <exclude body1="robot0_l_hand_yaw" body2="gripper0_left_left_hand"/>
    <exclude body1="robot0_l_hand_yaw" body2="gripper0_left_l_palm"/>
    <exclude body1="robot0_l_hand_roll" body2="gripper0_left_left_hand"/>
    <exclude body1="robot0_l_hand_roll" body2="gripper0_left_l_palm"/>
    <exclude body1="robot0_l_hand_pitch" body2="gripper0_left_left_hand"/>
    <exclude body1="robot0_l_hand_pitch" body2="gripper0_left_l_palm"/>
    <exclude name="gripper0_left_exclude_lh_palm_thumb_proximal_1" body1="gripper0_left_l_palm" body2="gripper0_left_l_thumb_proximal_1"/>
    <exclude name="gripper0_left_exclude_lh_palm_thumb_proximal_2" body1="gripper0_left_l_palm" body2="gripper0_left_l_thumb_proximal_2"/>
    <exclude name="gripper0_left_exclude_lh_palm_thumb_middle_2" body1="gripper0_left_l_palm" body2="gripper0_left_l_thumb_middle"/>
    <exclude name="gripper0_left_exclude_lh_palm_index_proximal" body1="gripper0_left_l_palm" body2="gripper0_left_l_index_proximal"/>
    <exclude name="gripper0_left_exclude_lh_palm_middle_proximal" body1="gripper0_left_l_palm" body2="gripper0_left_l_middle_proximal"/>
    <exclude name="gripper0_left_exclude_lh_palm_ring_proximal" body1="gripper0_left_l_palm" body2="gripper0_left_l_ring_proximal"/>
    <exclude name="gripper0_left_exclude_lh_palm_pinky_proximal" body1="gripper0_left_l_palm" body2="gripper0_left_l_pinky_proximal"/>
    <exclude name="gripper0_left_exclude_lh_palm_thumb_proximal_1_proximal_2" body1="gripper0_left_l_thumb_proximal_1" body2="gripper0_left_l_thumb_proximal_2"/>
    <exclude name="gripper0_left_exclude_lh_thumb_proximal_2_middle" body1="gripper0_left_l_thumb_proximal_2" body2="gripper0_left_l_thumb_middle"/>
    <exclude name="gripper0_left_exclude_lh_thumb_middle_distal" body1="gripper0_left_l_thumb_middle" body2="gripper0_left_l_thumb_distal"/>
    <exclude body1="cabinet" body2="cabinet_drawer"/>
  </contact>

  <actuator>
    <general name="robot0_r_shoulder_pitch" joint="robot0_r_shoulder_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_shoulder_roll" joint="robot0_r_shoulder_roll" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_shoulder_yaw" joint="robot0_r_shoulder_yaw" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_elbow_pitch" joint="robot0_r_elbow_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_wrist_yaw" joint="robot0_r_wrist_yaw" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_wrist_roll" joint="robot0_r_wrist_roll" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_r_wrist_pitch" joint="robot0_r_wrist_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_shoulder_pitch" joint="robot0_l_shoulder_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_shoulder_roll" joint="robot0_l_shoulder_roll" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_shoulder_yaw" joint="robot0_l_shoulder_yaw" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_elbow_pitch" joint="robot0_l_elbow_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_wrist_yaw" joint="robot0_l_wrist_yaw" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_wrist_roll" joint="robot0_l_wrist_roll" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="robot0_l_wrist_pitch" joint="robot0_l_wrist_pitch" ctrllimited="false" ctrlrange="-20000 20000" forcelimited="true" forcerange="-20000 20000" biastype="affine" biasprm="0 -1 -0.1"/>
    <general name="gripper0_right_pinky_distal_drive" joint="gripper0_right_joint_r_pinky_distal" ctrlrange="0 1.87" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_pinky_proximal_drive" joint="gripper0_right_joint_r_pinky_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_ring_distal_drive" joint="gripper0_right_joint_r_ring_distal" ctrlrange="0 1.75" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_ring_proximal_drive" joint="gripper0_right_joint_r_ring_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_middle_distal_drive" joint="gripper0_right_joint_r_middle_distal" ctrlrange="0 1.82" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_middle_proximal_drive" joint="gripper0_right_joint_r_middle_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_index_distal_drive" joint="gripper0_right_joint_r_index_distal" ctrlrange="0 1.82" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_index_proximal_drive" joint="gripper0_right_joint_r_index_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_thumb_distal_drive" joint="gripper0_right_joint_r_thumb_distal" ctrlrange="0 0.77" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_thumb_middle_drive" joint="gripper0_right_joint_r_thumb_middle" ctrlrange="0 0.68" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_thumb_proximal_2_drive" joint="gripper0_right_joint_r_thumb_proximal_2" ctrlrange="0 0.68" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_right_thumb_proximal_1_drive" joint="gripper0_right_joint_r_thumb_proximal_1" ctrlrange="0 1.3" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="4" biasprm="0 -4"/>
    <general name="gripper0_left_pinky_distal_drive" joint="gripper0_left_joint_l_pinky_distal" ctrlrange="0 1.87" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_pinky_proximal_drive" joint="gripper0_left_joint_l_pinky_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_ring_distal_drive" joint="gripper0_left_joint_l_ring_distal" ctrlrange="0 1.75" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_ring_proximal_drive" joint="gripper0_left_joint_l_ring_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_middle_distal_drive" joint="gripper0_left_joint_l_middle_distal" ctrlrange="0 1.82" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_middle_proximal_drive" joint="gripper0_left_joint_l_middle_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_index_distal_drive" joint="gripper0_left_joint_l_index_distal" ctrlrange="0 1.82" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_index_proximal_drive" joint="gripper0_left_joint_l_index_proximal" ctrlrange="0 1.62" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_thumb_distal_drive" joint="gripper0_left_joint_l_thumb_distal" ctrlrange="0 0.77" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_thumb_middle_drive" joint="gripper0_left_joint_l_thumb_middle" ctrlrange="0 0.68" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_thumb_proximal_2_drive" joint="gripper0_left_joint_l_thumb_proximal_2" ctrlrange="0 0.68" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="2" biasprm="0 -2"/>
    <general name="gripper0_left_thumb_proximal_1_drive" joint="gripper0_left_joint_l_thumb_proximal_1" ctrlrange="0 1.3" forcelimited="true" forcerange="-20 20" biastype="affine" gainprm="4" biasprm="0 -4"/>
  </actuator>

  <sensor>
    <force site="gripper0_right_ft_frame" name="gripper0_right_force_ee"/>
    <torque site="gripper0_right_ft_frame" name="gripper0_right_torque_ee"/>
    <force site="gripper0_left_ft_frame" name="gripper0_left_force_ee"/>
    <torque site="gripper0_left_ft_frame" name="gripper0_left_torque_ee"/>
  </sensor>
</mujoco>
