robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
          position: [0.7314503078118717, 0.5044844551334307, 0.3263834941992269]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.3877047618121733, 0.8355598563680604, 0.3763834941992268]
          orientation: [0, 0, 0.8503311232329246, 0.526248022192419]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.2627977471734964, 0.9648509439703808]
          position: [1.183613165575084, 0.7467756004917857, 0.3763834941992268]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.98866237340264, 0.272408906404122, 0.4263834941992269]
          orientation: [0, 0, 0.2696116675491862, 0.9629691317593452]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.4944907771793124, 0.6201531207001283, 0.4263834941992269]
          orientation: [0, 0, 0.5946046675206533, 0.8040182145714445]
      id: Object3
    - primitive_poses:
        - position: [0.672133298755877, 0.2605653179014602, 0.4263834941992269]
          orientation: [0, 0, 0.1501107848819513, 0.9886691824175186]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.8719475767749207, 0.7671982285240007, 0.4263834941992269]
          orientation: [0, 0, 0.646152388956491, 0.763208418615662]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
          position: [0.8925196993044761, 1.52896117249484, -0.1236165058007732]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1053575631263975, 1.092640451731358, -0.1236165058007732]
          orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.716681060746609, 0.04209935971402616, -0.1236165058007732]
          orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
          position: [0.9295189245685308, -0.3942213610494563, -0.1236165058007732]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.9110193119365035, 0.5673699057226922, 0.2263834941992268]
          orientation: [0, 0, 0.2503751228123312, 0.9681489027400227]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_model_name: panda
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
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world