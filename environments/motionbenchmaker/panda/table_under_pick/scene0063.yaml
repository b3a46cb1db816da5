fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8749720782484638, -0.06192698621778042, 0.3351346129688916]
          orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.1241645486703541, 0.9922616413292853]
          position: [0.9343626721762061, 0.2157776864657587, 0.3851346129688915]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [1.400896080317688, -0.1733903115959432, 0.3851346129688915]
          orientation: [0, 0, -0.5703061178952935, 0.821432244248544]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.4411767202054577, 0.8974202480158084]
          position: [1.017622345644163, -0.4101957916872527, 0.4351346129688916]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.8441094140674831, 0.1697350524173379, 0.4351346129688916]
          orientation: [0, 0, 0.5028414982589846, 0.864378636726209]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3737107122841096, 0.9275453107660582]
          position: [0.6804823976065937, -0.3138166061099371, 0.4351346129688916]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.5761032942668843, 0.8173768985815807]
          position: [1.069189633813855, -0.007408554081708374, 0.4351346129688916]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
          position: [1.761346334574208, 0.5532503617228508, -0.1148653870311085]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
          position: [0.8922378296455294, 0.7870246260477272, -0.1148653870311085]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
          position: [1.319772724182775, -1.088399036475764, -0.1148653870311085]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
          position: [0.4506642192540966, -0.8546247721508877, -0.1148653870311085]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.1310035942495079, 0.9913818932650073]
          position: [1.106005276914152, -0.1506872052140185, 0.2351346129688915]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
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
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]