fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9607726169354297, 0.4313832888806362, 0.4498666642232569]
          orientation: [0, 0, 0.1442159251431516, 0.989546242949315]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1442159251431516, 0.989546242949315]
          position: [0.7011416416071501, 0.6024708677133624, 0.4498666642232569]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1442159251431516, 0.989546242949315]
          position: [0.5587744341586166, 0.3797972275159962, 0.4498666642232569]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1442159251431517, 0.989546242949315]
          position: [1.102903821398903, 0.3044844266415376, 0.3698666642232568]
      id: shelf_bottom
    - primitive_poses:
        - position: [1.102903821398903, 0.3044844266415376, 0.6698666642232569]
          orientation: [0, 0, 0.1442159251431517, 0.989546242949315]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1442159251431517, 0.989546242949315]
          position: [1.245612148297769, -0.1747173402935672, 0.5198666642232568]
    - primitive_poses:
        - position: [0.960195494500038, 0.7836861935766425, 0.5198666642232568]
          orientation: [0, 0, 0.1442159251431517, 0.989546242949315]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
name: ""
robot_model_name: panda