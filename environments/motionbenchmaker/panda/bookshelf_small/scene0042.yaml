fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.2863500512886583, 1.107971922892836, 0.6513450972449131]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4426242669109933, 0.8912746192000143, 0.6513450972449131]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
    - primitive_poses:
        - position: [0.423238859968432, 0.6922154192127623, 0.6513450972449131]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1709236262671783, 1.220064820767228, 0.571345097244913]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
          position: [0.1709236262671783, 1.220064820767228, 0.871345097244913]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.6684219508375716, 1.17011067129342, 0.7213450972449129]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
    - primitive_poses:
        - position: [-0.3265746983032151, 1.270018970241036, 0.7213450972449129]
          orientation: [0, 0, 0.6708545673439154, 0.7415889356468367]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
name: ""