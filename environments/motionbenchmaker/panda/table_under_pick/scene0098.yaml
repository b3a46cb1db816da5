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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
          position: [0.449589970966554, 0.7152103537476091, 0.3162713544082409]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.04566924026753999, 0.913101619887106, 0.3662713544082408]
          orientation: [0, 0, 0.3322375404364515, 0.9431957467698512]
      id: Cube
    - primitive_poses:
        - position: [0.8124295267154781, 1.090562377128253, 0.3662713544082408]
          orientation: [0, 0, 0.05876125540845746, 0.998272064550953]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.1301101312357425, 0.991499548033088]
          position: [0.7163432513651774, 0.6794133010033776, 0.4162713544082409]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [0.1212338625604806, 0.670505968085774, 0.4162713544082409]
          orientation: [0, 0, 0.7222379947010475, 0.6916446190134132]
    - primitive_poses:
        - position: [0.5225094456493846, 0.3666764333436096, 0.4162713544082409]
          orientation: [0, 0, 0.6572702163868104, 0.7536550024055009]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.1125616462529696, 0.9936447432522457]
          position: [0.4257798777949663, 0.9247081214134349, 0.4162713544082409]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.2547074888949465, 1.750872998461411, -0.1337286455917592]
          orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3243568170289534, 1.061899465149084, -0.1337286455917592]
          orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.55610194070712, 0.6570848650496, -0.1337286455917592]
          orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
          position: [0.9770376347832198, -0.03188866826272715, -0.1337286455917592]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4222530139857568, 0.9064780152766775]
          position: [0.6158725618390831, 0.859492165099342, 0.2162713544082408]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world