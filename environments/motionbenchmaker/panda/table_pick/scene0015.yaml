robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.2640683170027757, 0.8955367521836987, 0.2813826708521467]
          orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.1250180391214105, 0.9921544687669543]
          position: [-0.08362236137744172, 0.9595034325597581, 0.3313826708521467]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1525393729864654, 0.9882973943550069]
          position: [0.4852526027878625, 1.500477613669213, 0.3313826708521467]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.1906473730817881, 0.9816585858316594]
          position: [0.5765157725612211, 1.032747875448112, 0.3813826708521467]
    - primitive_poses:
        - position: [-0.008968845562740912, 0.9050383044137045, 0.3813826708521467]
          orientation: [0, 0, -0.006993970523568059, 0.9999755418890581]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.2020556164780177, 0.9793740489974646]
          position: [0.3522566877264006, 0.6881378210168447, 0.3813826708521467]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.8502052450283004, 0.526451366534809]
          position: [0.1353158465976456, 1.244048213235701, 0.3813826708521467]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
          position: [-0.2372560956236581, 1.860613734248496, -0.1686173291478534]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.5833172859597654, 1.029805902952259, -0.1686173291478534]
          orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.332047585713678, 1.20694259694696, -0.1686173291478534]
          orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.985986395377571, 0.3761347656507227, -0.1686173291478534]
          orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
    - id: table_top
      primitive_poses:
        - position: [0.3743651498769565, 1.118374249949609, 0.1813826708521466]
          orientation: [0, 0, 0.5547465936322702, 0.8320193608645131]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""