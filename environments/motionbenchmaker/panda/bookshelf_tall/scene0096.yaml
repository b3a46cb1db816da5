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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [1.226746069469924, 0.1493283587791488, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [0.9817336667361184, 0.3702541712662136, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8227289939731313, 0.1334526166369145, 0.6799999999999999]
          orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [1.198153048308749, 0.3014984985845792, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [1.045040370906292, 0.03334014004530397, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [0.8373232330589178, 0.05578305560943156, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.234936514150109, 0.1057393618338133, 0.3800000000000001]
          orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
      id: Can7
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
          position: [0.9438620068386711, 0.5718046037571827, 0.3800000000000001]
    - primitive_poses:
        - position: [0.7352121853944295, 0.5992111988335095, 0.3800000000000001]
          orientation: [0, 0, 0.09273453619130703, 0.9956908685919456]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
          position: [1.29560717719215, 0.3243610409091265, 0]
    - primitive_poses:
        - position: [1.29560717719215, 0.3243610409091265, 0.3]
          orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
          position: [1.29560717719215, 0.3243610409091265, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
          position: [1.29560717719215, 0.3243610409091265, 0.9000000000000001]
    - primitive_poses:
        - position: [1.387942108080944, -0.1670392648882566, 0.12]
          orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.09273453619130703, 0.9956908685919457]
          position: [1.203272246303356, 0.8157613467065097, 0.12]