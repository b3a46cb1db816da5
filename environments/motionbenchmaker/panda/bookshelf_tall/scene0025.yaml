world:
  collision_objects:
    - primitive_poses:
        - position: [0.3759344234845522, 1.14284217510277, 0.6799999999999999]
          orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.5195816388436099, 0.8585937206900499, 0.6799999999999999]
          orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
          position: [0.3077724799976019, 0.7347572544274291, 0.6799999999999999]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5316497487346108, 1.072570246614604, 0.08000000000000007]
          orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
    - primitive_poses:
        - orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
          position: [0.3791720389628453, 0.921958411005716, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
          position: [0.08340527351961802, 0.8360107197712628, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4692959721696886, 1.100709545817819, 0.3800000000000001]
          orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
          position: [0.4490730113973639, 0.8904131785227626, 0.3800000000000001]
    - primitive_poses:
        - position: [0.139403349196934, 0.8107396505097625, 0.3800000000000001]
          orientation: [0, 0, 0.5425227376598679, 0.8400411175186855]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.538581199231243, 1.179153528783286, 0]
          orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
          position: [0.538581199231243, 1.179153528783286, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.538581199231243, 1.179153528783286, 0.6000000000000001]
          orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
          position: [0.538581199231243, 1.179153528783286, 0.9000000000000001]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9943226060543352, 0.9734844496612439, 0.12]
          orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.0828397924081509, 1.384822607905328, 0.12]
          orientation: [0, 0, 0.542522737659868, 0.8400411175186855]
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]