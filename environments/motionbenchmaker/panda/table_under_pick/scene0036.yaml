robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7336399751164443, 0.505549262376243, 0.3477766999765314]
          orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.8289506881443266, 0.5593216933259852]
          position: [0.4039537608766736, 0.6969068408941104, 0.3977766999765314]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.085770473488811, 0.769865602422328, 0.3977766999765314]
          orientation: [0, 0, 0.8273761962047746, 0.5616481371407889]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.7701122168296808, 0.6379084366033065]
          position: [0.8671903231005894, 0.4371025254126777, 0.4477766999765314]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.4307305493015904, 0.6511461781734272, 0.4477766999765314]
          orientation: [0, 0, -0.4189156382209643, 0.9080251582714668]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.603966377136484, 0.1878762408420606, 0.4477766999765314]
          orientation: [0, 0, 0.4805655030682535, 0.8769588344162778]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05200281506903916, 0.9986469382243633]
          position: [0.7299735652243751, 0.7061831266723937, 0.4477766999765314]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9265276806651273, 1.55000223488447, -0.1022233000234686]
          orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
          position: [0.1188077714346764, 1.153027993613387, -0.1022233000234686]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
          position: [1.676367914177174, 0.02430907300472954, -0.1022233000234686]
    - primitive_poses:
        - position: [0.8686480049467227, -0.3726651682663539, -0.1022233000234686]
          orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2264215473275324, 0.974029405565256]
          position: [0.897587842805925, 0.5886685333090581, 0.2477766999765313]
      id: table_top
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
name: ""
robot_model_name: panda