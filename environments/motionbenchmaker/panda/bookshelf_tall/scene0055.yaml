fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
robot_model_name: panda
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8071442311895475, -0.9790745826868443, 0.6799999999999999]
          orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.3282335889203505, -0.9441120354895582, 0.6799999999999999]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.219006244989546, -0.771380752319031, 0.6799999999999999]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.305118957782994, -1.166162794826015, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.009222609830362383, -1.062996874345826, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1935224509765249, -0.7808777193304069, 0.08000000000000007]
          orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.1451467532097465, -1.225779143506001, 0.3800000000000001]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
          position: [0.7330525141282268, -0.7932494136870331, 0.3800000000000001]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [0.3049834377381485, -0.7393398967522744, 0.3800000000000001]
          orientation: [0, 0, -0.5704357833238249, 0.8213422046283354]
    - primitive_poses:
        - orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
          position: [0.4871650880618483, -1.205038574730438, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.4871650880618483, -1.205038574730438, 0.3]
          orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4871650880618483, -1.205038574730438, 0.6000000000000001]
          orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
      id: shelf_middle_top
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
          position: [0.4871650880618483, -1.205038574730438, 0.9000000000000001]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.01864210418776657, -1.379641591834173, 0.12]
          orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.9556880719359301, -1.030435557626704, 0.12]
          orientation: [0, 0, -0.5704357833238248, 0.8213422046283354]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box