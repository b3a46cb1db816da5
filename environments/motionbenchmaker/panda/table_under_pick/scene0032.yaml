name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
          position: [0.23519682472731, -0.8283685230232294, 0.2656198478001952]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [0.6111810842900768, -0.6420812996842614, 0.3156198478001951]
          orientation: [0, 0, -0.321699812362977, 0.9468417136594826]
    - id: Object1
      primitive_poses:
        - position: [0.3575911048286342, -1.366990362711459, 0.3156198478001951]
          orientation: [-0, -0, -0.9644922836155525, 0.2641110274980142]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.978793767998474, 0.2048481382081607]
          position: [0.06065715656273829, -1.114687917910684, 0.3656198478001951]
    - primitive_poses:
        - position: [0.3826677853539198, -0.5411894136635298, 0.3656198478001951]
          orientation: [0, 0, -0.4153277731083558, 0.9096718314232084]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.1272090911473824, 0.9918759232532348]
          position: [-0.07287773383986462, -0.7735705257276115, 0.3656198478001951]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4438594759669811, -1.073104312858753, 0.3656198478001951]
          orientation: [0, 0, -0.862329325465011, 0.5063478393782874]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.148285023304954, -1.358786872005336, -0.1843801521998049]
          orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
    - primitive_poses:
        - orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
          position: [0.9835873021150043, -0.473984825988919, -0.1843801521998049]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [-0.5230077302816116, -1.669882567586352, -0.1843801521998049]
          orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.6877054514715611, -0.7850805215699347, -0.1843801521998049]
          orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.2302897859166964, -1.071933696787636, 0.1656198478001951]
          orientation: [0, 0, -0.6391410376478605, 0.7690895487486593]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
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