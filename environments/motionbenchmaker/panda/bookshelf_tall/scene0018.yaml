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
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [1.199307398835591, -0.2814773665475526, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [0.9763617418343833, -0.2958685471636317, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6525004496570919, -0.5506758731505013, 0.6799999999999999]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9668789689568654, -0.8352027341630507, 0.08000000000000007]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [0.8463513565932886, -0.6055985074745107, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6946089891785527, -0.4503586850232205, 0.08000000000000007]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
    - primitive_poses:
        - position: [1.211114134453866, -0.2533496154631455, 0.3800000000000001]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [0.9391380557651984, -0.3845483152256449, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [0.7748360983898189, -0.2592298047742937, 0.3800000000000001]
    - primitive_poses:
        - position: [1.177354992962601, -0.592147095001299, 0]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [1.177354992962601, -0.592147095001299, 0.3]
    - primitive_poses:
        - position: [1.177354992962601, -0.592147095001299, 0.6000000000000001]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.177354992962601, -0.592147095001299, 0.9000000000000001]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
          position: [0.9838351682163907, -1.053178631265573, 0.12]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [1.370874817708811, -0.1311155587370255, 0.12]
          orientation: [0, 0, -0.197404315392867, 0.9803221594273351]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda