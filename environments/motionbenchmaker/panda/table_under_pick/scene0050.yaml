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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8798917157163614, -0.008291253647426696, 0.3941622168691501]
          orientation: [0, 0, -0.06922264725225118, 0.9976012355181756]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8226663888484317, 0.3338003926504198, 0.44416221686915]
          orientation: [0, 0, 0.4709966933590283, 0.8821349754118478]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [1.506582689457226, -0.09021845709725197, 0.44416221686915]
          orientation: [0, 0, -0.07008570442911237, 0.9975409736119489]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.076438156226421, -0.2728407993332305, 0.4941622168691501]
          orientation: [0, 0, -0.3018711883828685, 0.9533487219398339]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.7203733474551546, 0.2439616653394779, 0.4941622168691501]
          orientation: [0, 0, 0.3892342240797318, 0.9211388162514101]
    - primitive_poses:
        - position: [0.692173876962238, -0.2685752623110441, 0.4941622168691501]
          orientation: [0, 0, 0.6230403249380674, 0.7821897170770448]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.128119567184798, 0.1114326507038546, 0.4941622168691501]
          orientation: [0, 0, -0.4635636607842405, 0.8860636164521787]
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.672839359989959, 0.7365316170444007, -0.05583778313084997]
          orientation: [0, 0, -0.06922264725225119, 0.9976012355181756]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.06922264725225119, 0.9976012355181756]
          position: [0.7814645547966562, 0.8608334942088331, -0.05583778313084997]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.438046925346031, -0.9471763483207265, -0.05583778313084997]
          orientation: [0, 0, -0.06922264725225119, 0.9976012355181756]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.06922264725225119, 0.9976012355181756]
          position: [0.5466721201527285, -0.8228744711562941, -0.05583778313084997]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.06922264725225119, 0.9976012355181756]
          position: [1.109755740071344, -0.04317142705594672, 0.29416221686915]
robot_model_name: panda