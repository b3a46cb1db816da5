robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [1.023891349398178, -0.4703980308360113, 0.6799999999999999]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [0.9578921500183045, -0.0297727568343486, 0.6799999999999999]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.7346261222871376, -0.0687766705536895, 0.6799999999999999]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.13849787043469, -0.1208733842939774, 0.08000000000000007]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [0.7591571022266471, -0.635870880280248, 0.08000000000000007]
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [0.7426046429939223, -0.04444393970429258, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [0.9551609524271591, -0.6800106034079982, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [0.8799296896059313, -0.2675410894975529, 0.3800000000000001]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6754397649456493, -0.2492820243747301, 0.3800000000000001]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.141171936376523, -0.4336722198866639, 0]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [1.141171936376523, -0.4336722198866639, 0.3]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.141171936376523, -0.4336722198866639, 0.6000000000000001]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [1.141171936376523, -0.4336722198866639, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9853864438003902, -0.9087836597645219, 0.12]
          orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.1577610855760756, 0.9874773110699092]
          position: [1.296957428952656, 0.04143921999119428, 0.12]
name: ""
robot_model_name: panda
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