robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.541216446984188, 0.2637176849823207, -0.3829504734579985]
          orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
          position: [0.5691846842059168, 0.1841272668976965, -0.4929504734579986]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - id: side_back
      primitive_poses:
        - position: [0.8993904956191557, 0.3001622707065662, -0.1329504734579985]
          orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [-0.06438988593955243, 0.3774582942614701, 0.1553427013267531, 0.9106304540407267]
          position: [0.6635292017525565, 0.2172801251288022, 0.4170495265420015]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
          position: [0.2389788727926778, 0.06809226308882681, -0.2329504734579986]
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
          position: [0.6852196880147866, -0.1460785445155425, -0.1329504734579985]
      id: side_left
    - primitive_poses:
        - position: [0.4531496803970471, 0.5143330783109356, -0.1329504734579985]
          orientation: [0, 0, 0.1681588899428198, 0.9857599036952145]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]