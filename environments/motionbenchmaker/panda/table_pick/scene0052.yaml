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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3685645853972873, -0.8140545737896001, 0.257352114067849]
          orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1154199851565168, 0.9933167808038226]
          position: [0.628496882058686, -0.663754322652748, 0.3073521140678489]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [-0, -0, -0.9868223063103031, 0.1618077123267442]
          position: [0.3349917339343182, -1.296690394438303, 0.3073521140678489]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.1640528926512689, -1.135127931189726, 0.3573521140678489]
          orientation: [0, 0, -0.7180501311767414, 0.6959913858066525]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.8001959645796037, 0.5997386249613389]
          position: [0.4986069002533599, -0.5231700386223728, 0.3573521140678489]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3299082832360849, 0.9440129896628644]
          position: [0.03334117310399132, -0.6378065534080517, 0.3573521140678489]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.647254368681036, 0.7622740860237303]
          position: [0.5416827498311346, -1.034744437725991, 0.3573521140678489]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
          position: [1.303442991400008, -1.302280576111169, -0.1926478859321511]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.101965349575893, -0.4251222324553649, -0.1926478859321511]
          orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
          position: [-0.3534116577276226, -1.682849455112274, -0.1926478859321511]
    - primitive_poses:
        - orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
          position: [-0.5548892995517367, -0.8056911114564693, -0.1926478859321511]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.6229510227653383, 0.7822608409192032]
          position: [0.3742768459241355, -1.053985843783819, 0.1573521140678489]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]