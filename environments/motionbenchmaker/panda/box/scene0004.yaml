robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.5146836211377345, -0.2919516708724758, -0.3940758543446445]
          orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
          position: [0.5062476697617246, -0.3084493312358456, -0.5040758543446446]
    - primitive_poses:
        - orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
          position: [0.8178706094766452, -0.467795317829267, -0.1440758543446445]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - primitive_poses:
        - orientation: [0.08965709356663996, 0.3722666072739669, -0.2163006643748703, 0.8981053397418939]
          position: [0.5952827953945591, -0.3539767559768231, 0.4059241456553555]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [0.1946247300468039, -0.1491033446424241, -0.2440758543446446]
          orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
          position: [0.3469016831683032, -0.6200722709507663, -0.1440758543446445]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.6655936563551461, 0.003173608479075135, -0.1440758543446445]
          orientation: [0, 0, -0.2341460480892801, 0.9722014339447215]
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world