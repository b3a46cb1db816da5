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
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.4894165978111932, 0.7752260832563449, 0.3075762353806704]
          orientation: [0, 0, 0.4073352962505978, 0.9132786849743278]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.2562987175053459, 0.9665976243531301]
          position: [0.07531176036245341, 0.9148966758127884, 0.3575762353806703]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - position: [0.7711488727689697, 1.034553652884681, 0.3575762353806703]
          orientation: [0, 0, 0.6157434038466684, 0.7879467371715669]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.7461523051776486, 0.858987655990876, 0.4075762353806703]
          orientation: [0, 0, 0.8895236910954829, 0.4568890488727734]
    - primitive_poses:
        - position: [0.2158624282816046, 0.8557149177337837, 0.4075762353806703]
          orientation: [0, 0, 0.1378147504399772, 0.9904580226143693]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.3721641118537064, 0.4762507705673756, 0.4075762353806703]
          orientation: [0, 0, -0.06354151382446772, 0.9979791961864209]
    - primitive_poses:
        - orientation: [0, 0, 0.9088236627966423, 0.4171804764618006]
          position: [0.5728762654295456, 1.010224039028694, 0.4075762353806703]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4073352962505979, 0.9132786849743278]
          position: [0.2824639032544441, 1.806031021785993, -0.1424237646193297]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.3188764183167436, 1.136411863119919, -0.1424237646193297]
          orientation: [0, 0, 0.4073352962505979, 0.9132786849743278]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.547300091845917, 0.6701659699293046, -0.1424237646193297]
          orientation: [0, 0, 0.4073352962505979, 0.9132786849743278]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9459597702747289, 0.0005468112632309036, -0.1424237646193297]
          orientation: [0, 0, 0.4073352962505979, 0.9132786849743278]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.6142118367645866, 0.9032889165246119, 0.2075762353806703]
          orientation: [0, 0, 0.4073352962505979, 0.9132786849743278]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]