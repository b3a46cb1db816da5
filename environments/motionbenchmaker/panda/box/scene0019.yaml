robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.5598685534249439, -0.1596599174223624, -0.4297378717120664]
          orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
          position: [0.4983070524798132, -0.277322593268693, -0.5397378717120664]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
          position: [0.8084253284872608, -0.4395775003937734, -0.1797378717120664]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.5869122741962268, -0.3236811381615732, 0.3702621282879336]
          orientation: [0.09139780497027637, 0.3718430617407059, -0.220500187447873, 0.8970835223196142]
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.1881887764723654, -0.1150676861436127, -0.2797378717120665]
          orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
    - primitive_poses:
        - position: [0.3360521453547328, -0.5874408692761408, -0.1797378717120664]
          orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.238692043055339, 0.9710953138503285]
          position: [0.6605619596048936, 0.03279568273875469, -0.1797378717120664]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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