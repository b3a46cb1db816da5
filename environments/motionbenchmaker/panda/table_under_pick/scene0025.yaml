name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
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
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
world:
  collision_objects:
    - primitive_poses:
        - position: [0.699833107570462, 0.5589583383312789, 0.3722271483927454]
          orientation: [0, 0, 0.2852969647330082, 0.9584391696472618]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.5057157067413411, 0.8601262037201139, 0.4222271483927453]
          orientation: [0, 0, 0.4838988201639929, 0.8751239522741311]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.1051050972235851, 0.9944611196711618]
          position: [1.126783101969373, 0.7873658516987274, 0.4222271483927453]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.6320151997705393, 0.7749559905304336]
          position: [1.019691429511594, 0.3963382609711628, 0.4722271483927454]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.01709030250176475, 0.9998539501149146]
          position: [0.5008151872350479, 0.6938082097159561, 0.4722271483927454]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.7865224844269814, 0.3214692313319933, 0.4722271483927454]
          orientation: [0, 0, 0.7246566576288275, 0.6891100990075655]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1116075226034913, 0.9937523639711813]
          position: [0.8810890054959964, 0.8297348771990194, 0.4722271483927454]
    - primitive_poses:
        - position: [0.8330640002241876, 1.631580725328953, -0.07777285160725467]
          orientation: [0, 0, 0.2852969647330081, 0.9584391696472618]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2852969647330081, 0.9584391696472618]
          position: [0.07957384477874851, 1.139389110562094, -0.07777285160725467]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.2852969647330081, 0.9584391696472618]
          position: [1.762759272561588, 0.2083215428209019, -0.07777285160725467]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.2852969647330081, 0.9584391696472618]
          position: [1.009269117116149, -0.2838700719459573, -0.07777285160725467]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2852969647330081, 0.9584391696472618]
          position: [0.9211665586701685, 0.6738553266914979, 0.2722271483927453]