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
      primitive_poses:
        - position: [0.9043776370995572, -0.672299051504339, 0.6799999999999999]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      id: Can1
    - id: Can2
      primitive_poses:
        - position: [0.7127038940142693, -0.6088320435892479, 0.6799999999999999]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - position: [0.6088027855590245, -0.3670188036762854, 0.6799999999999999]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.06921798797747, -0.3373580350452062, 0.08000000000000007]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [0.6598193048344224, -0.71628885231711, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [0.597568624086533, -0.3898456263724416, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [1.168345676824793, -0.1359393369840882, 0.3800000000000001]
      id: Can7
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [0.7735432365981388, -0.4852118793684186, 0.3800000000000001]
    - primitive_poses:
        - position: [0.4978177217501676, -0.5925306391336873, 0.3800000000000001]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.085440128803625, -0.5308616316365087, 0]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.085440128803625, -0.5308616316365087, 0.3]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [1.085440128803625, -0.5308616316365087, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.085440128803625, -0.5308616316365087, 0.9000000000000001]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
          position: [0.8646559984940728, -0.9794754608966585, 0.12]
    - primitive_poses:
        - position: [1.306224259113177, -0.08224780237635909, 0.12]
          orientation: [0, 0, -0.2266851797975562, 0.9739680843129048]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
robot_model_name: panda