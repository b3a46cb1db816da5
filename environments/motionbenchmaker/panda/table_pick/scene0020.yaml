name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
          position: [0.1452731583669112, 0.8962865526459088, 0.3018722259117665]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.8202189138441548, 0.5720497647690409]
          position: [-0.2929713719774815, 0.9007985425956057, 0.3518722259117665]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.07991408361664003, 0.9968017552350681]
          position: [0.2361987379498649, 1.319534495765386, 0.3518722259117665]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.2120289670505146, 0.9772633816589525]
          position: [0.3632437659617326, 1.068128495776848, 0.4018722259117665]
    - primitive_poses:
        - orientation: [0, 0, 0.9570390993620804, 0.2899588975910518]
          position: [-0.202230285847164, 0.7326444537495997, 0.4018722259117665]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.1989721780107344, 0.5835773707937933, 0.4018722259117665]
          orientation: [0, 0, 0.03279207588525577, 0.9994621952626001]
    - id: Object5
      primitive_poses:
        - position: [0.06950249200781244, 1.107475438667169, 0.4018722259117665]
          orientation: [0, 0, 0.9268121253760033, 0.375525344359093]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3915931353525825, 1.820427907682174, -0.1481277740882335]
          orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
    - primitive_poses:
        - position: [-0.7199391645067031, 0.9824607930895298, -0.1481277740882335]
          orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.191233636655745, 1.200218741502168, -0.1481277740882335]
          orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
          position: [0.8628876075016243, 0.3622516269095241, -0.1481277740882335]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5635472822743641, 0.826083809695589]
          position: [0.2356472360745209, 1.091339767295849, 0.2018722259117665]
      id: table_top
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world