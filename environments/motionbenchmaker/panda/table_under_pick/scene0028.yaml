world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.05752798568407585, 0.9983438940881707]
          position: [0.8470823750003683, 0.2739702399368433, 0.2874665776124243]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.2829189758120518, 0.9591438125356695]
          position: [0.8043017545699349, 0.577061859800809, 0.3374665776124243]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.375385008722478, 0.3260052963076001, 0.3374665776124243]
          orientation: [0, 0, 0.5384166623997061, 0.84267876302323]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.5342669002912434, 0.8453158458547826]
          position: [1.078120568889381, -0.0002298254877245443, 0.3874665776124243]
    - primitive_poses:
        - position: [0.7304890206742566, 0.3868514933163026, 0.3874665776124243]
          orientation: [0, 0, -0.59628622962313, 0.8027719055633622]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.7745108614204685, -0.01121399070553541, 0.3874665776124243]
          orientation: [0, 0, 0.3759558853378985, 0.9266375625236638]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.9561065520523083, 0.4591907372261024, 0.3874665776124243]
          orientation: [0, 0, -0.3949947785096835, 0.9186833649033197]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.415586920927531, 1.195161625024223, -0.1625334223875757]
          orientation: [0, 0, 0.05752798568407586, 0.9983438940881708]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.05752798568407586, 0.9983438940881708]
          position: [0.5215439653738918, 1.091782741179823, -0.1625334223875757]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.610858145966953, -0.4935861799104284, -0.1625334223875757]
          orientation: [0, 0, 0.05752798568407586, 0.9983438940881708]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.05752798568407586, 0.9983438940881708]
          position: [0.7168151904133138, -0.5969650637548284, -0.1625334223875757]
    - primitive_poses:
        - position: [1.066201055670422, 0.2990982806346973, 0.1874665776124242]
          orientation: [0, 0, 0.05752798568407586, 0.9983438940881708]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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