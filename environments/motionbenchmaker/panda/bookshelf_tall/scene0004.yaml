world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
          position: [0.2330953380960123, 1.211347025360713, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1466468312771311, 1.064567899428737, 0.6799999999999999]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
          position: [-0.01074019832339224, 0.8426526581876362, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1446836822534961, 1.224229646900951, 0.08000000000000007]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.08158998190983058, 1.031311102484735, 0.08000000000000007]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.05856593326933443, 0.8496214321272372, 0.08000000000000007]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0116141155365343, 1.243619453032301, 0.3800000000000001]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4803323474543835, 0.9732096345457163, 0.3800000000000001]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4343013267555474, 0.7778048563605264, 0.3800000000000001]
          orientation: [0, 0, 0.6541448106371373, 0.7563693322157528]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2275820294791329, 1.313206400025295, 0]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2275820294791329, 1.313206400025295, 0.3]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2275820294791329, 1.313206400025295, 0.6000000000000001]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2275820294791329, 1.313206400025295, 0.9000000000000001]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.7223571030731446, 1.241111833308791, 0.12]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2671930441148786, 1.385300966741799, 0.12]
          orientation: [0, 0, 0.6541448106371374, 0.7563693322157528]
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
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