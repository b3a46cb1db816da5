fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8722598546717976, 0.2829545995878907, 0.2259310432510518]
          orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.2424952916466785, 0.9701525826019288]
          position: [0.6052765613703639, 0.7918000889865855, 0.2759310432510518]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.6639254659400059, 0.7477987534600109]
          position: [1.272985538565075, 0.4860225650631185, 0.2759310432510518]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.136551273167761, 0.2417920341138083, 0.3259310432510518]
          orientation: [0, 0, 0.03613553837395567, 0.9993468981622069]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, -0.4316466251620704, 0.9020427877801558]
          position: [0.592304455889709, 0.4567140250708852, 0.3259310432510518]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6935426361343017, 0.09969559956620133, 0.3259310432510518]
          orientation: [0, 0, 0.1383472152596975, 0.9903837882507402]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.3885300386392798, 0.9214360580501285]
          position: [1.034157582517069, 0.4589159521450592, 0.3259310432510518]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
          position: [1.354020853256444, 1.264088787548526, -0.2240689567489483]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.4649235572250548, 1.12442491179795, -0.2240689567489483]
          orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.617830396340865, -0.41531721606632, -0.2240689567489483]
          orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7287331003094759, -0.5549810918168958, -0.2240689567489483]
          orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.0778271017084623, 0.996966871184625]
          position: [1.04137697678296, 0.3545538478658153, 0.1259310432510517]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top