robot_model_name: panda
name: ""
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
          position: [0.1450292418070083, 0.8725705403720794, 0.2852207326678407]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.6516513527291934, 0.7585186316012367]
          position: [-0.2912204079496553, 0.9956000977460534, 0.3352207326678406]
    - primitive_poses:
        - position: [0.3083764165738748, 1.314558206718579, 0.3352207326678406]
          orientation: [0, 0, 0.7426022417097727, 0.6697327157961005]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.2315178344622527, 0.9728306596350205]
          position: [0.4012580362393694, 0.9674222368865123, 0.3852207326678407]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [-0.1666628587234673, 0.7162678318376475, 0.3852207326678407]
          orientation: [0, 0, 0.924579790172782, 0.3809884664974184]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.8536605048559128, 0.5208298594062638]
          position: [0.328342894918263, 0.5613877332211208, 0.3852207326678407]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9183255773529313, 0.3958258884653775]
          position: [-0.02051986197520117, 1.131253055621928, 0.3852207326678407]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
          position: [-0.4221469342225701, 1.757975129328001, -0.1647792673321594]
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.712804863930553, 0.9062017041157152, -0.1647792673321594]
          orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
          position: [1.186758424511748, 1.208954595435145, -0.1647792673321594]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.8961004948037646, 0.3571811702228588, -0.1647792673321594]
          orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5818276139755264, 0.813312134186836]
          position: [0.2369767802905972, 1.05757814977543, 0.1852207326678406]
      id: table_top