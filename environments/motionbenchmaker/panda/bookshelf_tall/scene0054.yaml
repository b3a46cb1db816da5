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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
          position: [0.4136815014520936, -1.2251486900136, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
          position: [0.5326851001370849, -1.015430075345302, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
          position: [-0.1137128624268568, -0.8644383475457469, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
          position: [0.4235761500057043, -1.224389504331688, 0.08000000000000007]
      id: Can4
    - primitive_poses:
        - position: [-0.2313592897854004, -1.074052830669265, 0.08000000000000007]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.1840860211690143, -0.8698378616587088, 0.08000000000000007]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
          position: [-0.2390782686160428, -1.275232921755571, 0.3800000000000001]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.134658101000522, -1.066633248503041, 0.3800000000000001]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.05697639612822231, -0.8600851345313715, 0.3800000000000001]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170519]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
          position: [0.1638796049781699, -1.344609133328074, 0]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
          position: [0.1638796049781699, -1.344609133328074, 0.3]
    - primitive_poses:
        - position: [0.1638796049781699, -1.344609133328074, 0.6000000000000001]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.1638796049781699, -1.344609133328074, 0.9000000000000001]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3346551073006672, -1.382860154923022, 0.12]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
    - primitive_poses:
        - position: [0.6624143172570069, -1.306358111733125, 0.12]
          orientation: [0, 0, -0.6795211390420842, 0.7336559286170518]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: panda