fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5716515172487704, 0.8204965221298495]
          position: [0.1098845156190444, 0.8601552030486472, 0.3107347424565259]
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.9349761303786952, 0.3547106364659525]
          position: [-0.214497764287418, 0.8543113124836206, 0.3607347424565258]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.2662424181142635, 1.344638871469879, 0.3607347424565258]
          orientation: [0, 0, 0.1576203479835939, 0.9874997852665744]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.002789862930595899, 0.9999961083248416]
          position: [0.3461257820703711, 1.010247708213222, 0.4107347424565259]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.1847146442213676, 0.8353222679225595, 0.4107347424565259]
          orientation: [0, 0, 0.02138240854798036, 0.9997713701665432]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.9821920776209083, 0.187879542948996]
          position: [0.3671782681658449, 0.6105152274031491, 0.4107347424565259]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.09356423281994042, 1.194134914511903, 0.4107347424565259]
          orientation: [0, 0, 0.5319522432749622, 0.8467743565287835]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5716515172487705, 0.8204965221298495]
          position: [-0.4238243384495274, 1.779123198400055, -0.1392652575434742]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.7356105155384489, 0.9348546512088928, -0.1392652575434742]
          orientation: [0, 0, 0.5716515172487705, 0.8204965221298495]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.170905139578224, 1.190193752787647, -0.1392652575434742]
          orientation: [0, 0, 0.5716515172487705, 0.8204965221298495]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.5716515172487705, 0.8204965221298495]
          position: [0.8591189624893019, 0.3459252055964853, -0.1392652575434742]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5716515172487705, 0.8204965221298495]
          position: [0.2176473120198873, 1.06252420199827, 0.2107347424565258]
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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