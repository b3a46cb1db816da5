name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.3862418108044731, 1.223888459985825, 0.6799999999999999]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.1083377229737252, 1.083784761024842, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3433908572109617, 0.823054065999172, 0.6799999999999999]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
    - primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.1930739524990644, 1.269313804402834, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7086178998441919, 0.9426229030415537, 0.08000000000000007]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
    - primitive_poses:
        - position: [-0.06191554314539555, 0.9183658999249621, 0.08000000000000007]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.5887287302664872, 1.176271645588274, 0.3800000000000001]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitive_poses:
        - position: [0.467268600297566, 0.9993785929005554, 0.3800000000000001]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.02280247786118964, 0.898443614114519, 0.3800000000000001]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.3498736259900137, 1.335168606157012, 0]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
    - primitive_poses:
        - position: [0.3498736259900137, 1.335168606157012, 0.3]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.3498736259900137, 1.335168606157012, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.3498736259900137, 1.335168606157012, 0.9000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
          position: [0.8365967651791559, 1.22071081578053, 0.12]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitive_poses:
        - position: [-0.1368495131991285, 1.449626396533495, 0.12]
          orientation: [0, 0, 0.6209204535393541, 0.783873580608814]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]