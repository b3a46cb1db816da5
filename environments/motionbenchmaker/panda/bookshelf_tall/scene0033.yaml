name: ""
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
          position: [0.4551903179561569, 1.182135710875378, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
          position: [0.8704229707168178, 0.5813108296371602, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4317923867403867, 0.6833176266938675, 0.6799999999999999]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.496287132923214, 1.148308111567732, 0.08000000000000007]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8027787687179648, 0.636990107034617, 0.08000000000000007]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2480688253345177, 0.8345441152573591, 0.08000000000000007]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4919026838258455, 1.151917038132222, 0.3800000000000001]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8215349767223586, 0.621551502135135, 0.3800000000000001]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2733751792363499, 0.8137139560244625, 0.3800000000000001]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7716100898508604, 1.051203698903691, 0]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7716100898508604, 1.051203698903691, 0.3]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7716100898508604, 1.051203698903691, 0.6000000000000001]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7716100898508604, 1.051203698903691, 0.9000000000000001]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.157652805756417, 0.7334443221793188, 0.12]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.3855673739453038, 1.368963075628064, 0.12]
          orientation: [0, 0, 0.4268965018310967, 0.9043004902820592]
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