world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7163896536907158, 0.5457668536126754, 0.3709991453219716]
          orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5394209229204673, 0.8420362628269826]
          position: [0.5132842584112327, 0.8451376849075508, 0.4209991453219715]
    - id: Object1
      primitive_poses:
        - position: [1.143632771972671, 0.7386159729354196, 0.4209991453219715]
          orientation: [0, 0, 0.7506422652982103, 0.6607088538440901]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.2763908536093566, 0.9610453142495891]
          position: [0.9330327557484255, 0.4863006496387265, 0.4709991453219716]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4360952128897977, 0.8999005307780422]
          position: [0.4440932584178123, 0.6751512606632993, 0.4709991453219716]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.6548478751080515, 0.7557607164086195]
          position: [0.6406776202716303, 0.26555968789233, 0.4709991453219716]
    - primitive_poses:
        - orientation: [0, 0, -0.1609039542739376, 0.9869700692011945]
          position: [0.7280768100300595, 0.8481963045389888, 0.4709991453219716]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
          position: [0.8456347037806071, 1.643301708749145, -0.07900085467802848]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
          position: [0.06473441912959983, 1.195870434214188, -0.07900085467802848]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
          position: [1.690782666791081, 0.168267837741687, -0.07900085467802848]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
          position: [0.9098823821400737, -0.2791634367932698, -0.07900085467802848]
    - primitive_poses:
        - orientation: [0, 0, 0.2572285142188132, 0.9663506048390418]
          position: [0.8777585429603405, 0.6820691359779378, 0.2709991453219715]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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