robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
          position: [0.4348284729819246, 0.4098933124504486, -0.4129040356583578]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
          position: [0.3386656847444955, 0.4877598347035536, -0.5229040356583579]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.5589200173166878, 0.7597672408218025, -0.1629040356583578]
          orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
      id: side_back
    - primitive_poses:
        - position: [0.4015954940508363, 0.5654762364516247, 0.3870959643416423]
          orientation: [-0.164852385574526, 0.3456074540406716, 0.3977117604983343, 0.8337892624897664]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.1184113521723033, 0.2157524285853044, -0.2629040356583578]
          orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.6106730908627447, 0.2675055021313613, -0.1629040356583578]
          orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.06665827862624654, 0.7080141672757458, -0.1629040356583578]
          orientation: [0, 0, 0.4305240451685557, 0.9025791081848191]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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