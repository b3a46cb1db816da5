robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
          position: [0.850854936031274, -0.3995246465359154, 0.29478867655298]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.7173591600181924, 0.6967035492503202]
          position: [0.9231922129887274, -0.03375186090976035, 0.3447886765529799]
    - id: Object1
      primitive_poses:
        - position: [1.261330352877904, -0.6953722601237391, 0.3447886765529799]
          orientation: [0, 0, 0.254434449063785, 0.9670900222469511]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [0.8892447042531773, -0.6487748701729164, 0.3947886765529799]
          orientation: [0, 0, 0.0359746036886797, 0.999352704448956]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05517070635488851, 0.9984769367192727]
          position: [0.8594612859496363, -0.1208280562085301, 0.3947886765529799]
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.1608856060654398, 0.9869730603015241]
          position: [0.6190524185156849, -0.5155182724108973, 0.3947886765529799]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3754206470697708, 0.9268545396952612]
          position: [1.143925449855711, -0.4105626335226011, 0.3947886765529799]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
          position: [1.867132722052911, -0.04455714824272822, -0.1552113234470201]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
          position: [1.115191223978126, 0.4499971798882133, -0.1552113234470201]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.9329745466944666, -1.464891089050657, -0.1552113234470201]
          orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.1810330486196808, -0.9703367609197153, -0.1552113234470201]
          orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.2868008425576635, 0.9579902278772024]
          position: [1.024082885336296, -0.5074469545812219, 0.1947886765529799]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""