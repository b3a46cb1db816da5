robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.5503112088118405, -0.7331300650473757, 0.3624808864839786]
          orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitive_poses:
        - position: [0.7831095591483201, -0.4843721222812647, 0.4124808864839785]
          orientation: [0, 0, -0.5082700907452298, 0.8611977211150967]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [0.920618085065861, -1.119629577276684, 0.4124808864839785]
          orientation: [0, 0, -0.6813238678862075, 0.7319820947595493]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [0.452599364985746, -1.094202380128045, 0.4624808864839786]
          orientation: [-0, -0, -0.8797084147766693, 0.4755135171276624]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.02377707019353637, 0.9997172855027624]
          position: [0.5171596635785282, -0.4183377679522121, 0.4624808864839786]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.2745349617172803, -0.7605004834122754, 0.4624808864839786]
          orientation: [0, 0, -0.8468675402566462, 0.5318038823284928]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.8546370827183908, 0.5192258245143423]
          position: [0.8601530119635221, -0.6801972371515603, 0.4624808864839786]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
          position: [1.61909726840087, -0.7742553974635523, -0.08751911351602151]
    - primitive_poses:
        - orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
          position: [1.083024070972752, -0.05132695909693605, -0.08751911351602151]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
          position: [0.2535657737083725, -1.786838103716663, -0.08751911351602151]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
          position: [-0.2825074237197452, -1.063909665350047, -0.08751911351602151]
    - primitive_poses:
        - orientation: [0, 0, -0.4496460352147889, 0.8932068310394972]
          position: [0.6682949223405623, -0.9190825314067996, 0.2624808864839785]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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