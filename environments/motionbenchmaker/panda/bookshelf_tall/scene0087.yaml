robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6110744022626093, 1.001454682835734, 0.6799999999999999]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.6988662907782215, 0.6458618463985955, 0.6799999999999999]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.5497161181910888, 0.5114958764352169, 0.6799999999999999]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9310310726553351, 0.7027191553868235, 0.08000000000000007]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
    - primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.8633290621303127, 0.492307076981625, 0.08000000000000007]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.4880312472911803, 0.5690894950376472, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.7866252287831759, 0.8375472740908471, 0.3800000000000001]
    - primitive_poses:
        - position: [0.5331382996230722, 0.8005979198488321, 0.3800000000000001]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.3396059633465417, 0.7076704642405448, 0.3800000000000001]
    - primitive_poses:
        - position: [0.8068536939607835, 0.9554723376927893, 0]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.8068536939607835, 0.9554723376927893, 0.3]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.8068536939607835, 0.9554723376927893, 0.6000000000000001]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
          position: [0.8068536939607835, 0.9554723376927893, 0.9000000000000001]
    - primitive_poses:
        - position: [1.172319046186991, 0.614246494119689, 0.12]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.4413883417345758, 1.296698181265889, 0.12]
          orientation: [0, 0, 0.3984647492901972, 0.9171836476808232]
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]