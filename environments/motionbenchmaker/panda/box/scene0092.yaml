world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
          position: [0.5011316280742188, 0.2773526927799949, -0.4003112123133186]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
          position: [0.4967009540195395, 0.2870202632616961, -0.5103112123133187]
    - id: side_back
      primitive_poses:
        - position: [0.814877328697529, 0.4328413680331642, -0.1503112123133186]
          orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - position: [0.5876084896418222, 0.3286834360535441, 0.3996887876866815]
          orientation: [-0.08164387897651451, 0.374105731503482, 0.1969685226483013, 0.9025422869692359]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
          position: [0.1785245793415497, 0.1411991584902278, -0.2503112123133187]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
          position: [0.6425220587910078, -0.03115611141629362, -0.1503112123133186]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.2132189529300483, 0.9770044411932906]
          position: [0.3508798492480713, 0.6051966379396858, -0.1503112123133186]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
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
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world