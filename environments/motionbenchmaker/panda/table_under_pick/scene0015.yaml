robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [-0.07813710232652477, 0.8862944601871724, 0.3936938694743806]
          orientation: [0, 0, 0.6973122270001095, 0.7167675062920664]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8258458878403818, 0.5638958853699247]
          position: [-0.409558990571151, 0.8599026700289848, 0.4436938694743805]
      id: Cube
    - primitive_poses:
        - position: [0.05380061117039414, 1.265062933784614, 0.4436938694743805]
          orientation: [0, 0, 0.9705767806350738, 0.2407918455680254]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.211889807346697, 0.9726066636341381, 0.4936938694743805]
          orientation: [0, 0, 0.7227676136735264, 0.691091149288338]
    - id: Object3
      primitive_poses:
        - position: [-0.3351812641960899, 0.5975229577735879, 0.4936938694743805]
          orientation: [0, 0, 0.9887278406039078, 0.1497239366792545]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.147274791912759, 0.7432697020641403, 0.4936938694743805]
          orientation: [0, 0, 0.369234759961951, 0.9293361566386193]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.2481612468179721, 1.15881747165237, 0.4936938694743805]
          orientation: [0, 0, 0.6774121270874954, 0.7356037045004564]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6973122270001096, 0.7167675062920664]
          position: [-0.876947940427568, 1.52626198374919, -0.05630613052561953]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.9017081249646333, 0.6266026408522847, -0.05630613052561953]
          orientation: [0, 0, 0.6973122270001096, 0.7167675062920664]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.6973122270001096, 0.7167675062920664]
          position: [0.8224085961554743, 1.479492746290288, -0.05630613052561953]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6973122270001096, 0.7167675062920664]
          position: [0.797648411618409, 0.5798334033933834, -0.05630613052561953]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [-0.0396497644045794, 1.053047693571287, 0.2936938694743805]
          orientation: [0, 0, 0.6973122270001096, 0.7167675062920664]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]