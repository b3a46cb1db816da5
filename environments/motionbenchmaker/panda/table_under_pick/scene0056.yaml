name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6919745477694628, 0.721921896910772]
          position: [0.1317135064625298, -0.8699002143203586, 0.3943521346780041]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.5226091586291413, -0.8341055774684228, 0.4443521346780041]
          orientation: [0, 0, -0.6534832267420988, 0.7569409966217543]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.2383412997712325, -1.43578637932497, 0.4443521346780041]
          orientation: [-0, -0, -0.8997294763381887, 0.4364480145540918]
    - primitive_poses:
        - position: [-0.09148875396325318, -1.025863349922576, 0.4943521346780041]
          orientation: [-0, -0, -0.8921863059867072, 0.4516675717934524]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.2052609759489728, 0.9787072758248379]
          position: [0.3553765310603581, -0.6043015312289974, 0.4943521346780041]
    - primitive_poses:
        - orientation: [0, 0, -0.05965502363404421, 0.9982190531918441]
          position: [-0.09816790600477232, -0.760838202833047, 0.4943521346780041]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.4132655590561909, -1.010330754903023, 0.4943521346780041]
          orientation: [0, 0, -0.6373440529648106, 0.7705793652508408]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.055872485437998, -1.524985019021579, -0.05564786532199592]
          orientation: [0, 0, -0.6919745477694628, 0.7219218969107721]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, -0.6919745477694628, 0.7219218969107721]
          position: [1.017764280007352, -0.6257921783701111, -0.05564786532199592]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.6919745477694628, 0.7219218969107721]
          position: [-0.6426028802369967, -1.59696718483502, -0.05564786532199592]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.6807110856676422, -0.6977743441835526, -0.05564786532199592]
          orientation: [0, 0, -0.6919745477694628, 0.7219218969107721]
    - primitive_poses:
        - position: [0.1875806998851778, -1.111379681602566, 0.294352134678004]
          orientation: [0, 0, -0.6919745477694628, 0.7219218969107721]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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