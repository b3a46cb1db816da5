world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
          position: [0.2106355678340254, -0.8467050318379806, 0.3872718456091052]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.5944582338070066, -0.8074691460799156, 0.4372718456091051]
          orientation: [0, 0, -0.4459457819974351, 0.8950599753752237]
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.03445696748405132, 0.9994061823862224]
          position: [0.1757237737798132, -1.42239493104047, 0.4372718456091051]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.6541748524502456, 0.756343349558717]
          position: [0.05681470388304949, -0.9968258424936909, 0.4872718456091052]
    - primitive_poses:
        - orientation: [-0, -0, -0.9922425541190963, 0.1243169891656496]
          position: [0.4202858217343224, -0.7092115604356179, 0.4872718456091052]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [-0, -0, -0.9769642440684426, 0.2134030595183125]
          position: [-0.02702899517870061, -0.7442240334509079, 0.4872718456091052]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.538895239920094, -0.9698572244119483, 0.4872718456091052]
          orientation: [0, 0, -0.1748987630134031, 0.9845864221572332]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
          position: [1.121339239400635, -1.457882540835187, -0.06272815439089488]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
          position: [1.074269717802305, -0.5591142391375228, -0.06272815439089488]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.5763342193616208, -1.546791637187588, -0.06272815439089488]
          orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
          position: [-0.6234037409599504, -0.6480233354899232, -0.06272815439089488]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6883678273849714, 0.7253617953968172]
          position: [0.2489677492203421, -1.052952938162555, 0.2872718456091051]
      id: table_top
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world