fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.3935453948714, -1.1359233055199, 0.6799999999999999]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.3042507889724659, -0.956060301455908, 0.6799999999999999]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.1784585534064406, -0.790396285870455, 0.6799999999999999]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.7095791854688915, -1.01297394709708, 0.08000000000000007]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.003093931862431787, -1.073221957797493, 0.08000000000000007]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
    - primitive_poses:
        - position: [0.3636262121711136, -0.7183589103647202, 0.08000000000000007]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7683986096983633, -0.9900909178547292, 0.3800000000000001]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5973769343457267, -0.8420229023459574, 0.3800000000000001]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.4853921936417134, -0.6709872376355761, 0.3800000000000001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.4432177836054062, -1.223899854975272, 0]
    - primitive_poses:
        - orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
          position: [0.4432177836054062, -1.223899854975272, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.4432177836054062, -1.223899854975272, 0.6000000000000001]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4432177836054062, -1.223899854975272, 0.9000000000000001]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
    - primitive_poses:
        - position: [-0.02276097498095725, -1.405183600927058, 0.12]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9091965421917696, -1.042616109023486, 0.12]
          orientation: [0, 0, -0.5645496028235377, 0.8253991434159511]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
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