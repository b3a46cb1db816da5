world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
          position: [0.856809476383081, -0.3049519431137659, 0.3581242040647716]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.534341367091734, 0.8452687758426528]
          position: [1.049973655616833, 0.163511109029119, 0.4081242040647716]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.464595930335468, 0.8855227955934962]
          position: [1.368985203521365, -0.5349429703148352, 0.4081242040647716]
      id: Object1
    - primitive_poses:
        - position: [0.9522384040919016, -0.624730433659676, 0.4581242040647716]
          orientation: [0, 0, -0.8131758344845312, 0.5820180944011845]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, -0.06819503094729613, 0.997672009106248]
          position: [0.7634110386878649, -0.04119211187948302, 0.4581242040647716]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - position: [0.6483220104338411, -0.4452258626490042, 0.4581242040647716]
          orientation: [0, 0, 0.05213738487281246, 0.9986399216427433]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.350733220005998, 0.9364754179284281]
          position: [1.194055917489808, -0.2209663719017362, 0.4581242040647716]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
          position: [1.826109312459683, 0.2124596717270609, -0.09187579593522846]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.008878555495279, 0.5894661569118474, -0.09187579593522846]
          orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.113985951555087, -1.331198424761258, -0.09187579593522846]
          orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
          position: [0.2967551945906822, -0.9541919395764719, -0.09187579593522846]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.2144362674492193, 0.9767379828810012]
          position: [1.061432253525183, -0.3708661339247055, 0.2581242040647715]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]