fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.127954236556813, 0.6837710376393125, 0.6799999999999999]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.016931693342285, 0.4029751287582334, 0.6799999999999999]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8314686975059192, 0.3277345612932499, 0.6799999999999999]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.261215730491932, 0.3157908478544779, 0.08000000000000007]
    - primitive_poses:
        - position: [1.173876904051868, -0.03040383704303179, 0.08000000000000007]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9178550369765257, 0.08919257399804748, 0.08000000000000007]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.062385950733485, 0.864827316903912, 0.3800000000000001]
    - primitive_poses:
        - position: [1.024877411192358, 0.3810343064238357, 0.3800000000000001]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [0.8764169135955061, 0.2036172893137781, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.305423428023775, 0.4874018047212515, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.305423428023775, 0.4874018047212515, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.305423428023775, 0.4874018047212515, 0.6000000000000001]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
    - primitive_poses:
        - orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
          position: [1.305423428023775, 0.4874018047212515, 0.9000000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.475674790524834, 0.0172800401043246, 0.12]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
    - primitive_poses:
        - position: [1.135172065522717, 0.9575235693381784, 0.12]
          orientation: [0, 0, 0.1728532191863175, 0.9849475948581868]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
robot_model_name: panda
name: ""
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