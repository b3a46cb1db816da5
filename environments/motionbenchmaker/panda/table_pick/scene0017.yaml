robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
          position: [0.757653335758487, 0.5514915096838946, 0.2628606038935627]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.4131247043291333, 0.7561768762729234, 0.3128606038935627]
          orientation: [0, 0, 0.4188706984574329, 0.9080458897951041]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.5075046902207092, 0.86164899431496]
          position: [1.143440242382061, 0.8384444354466203, 0.3128606038935627]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1638070038978888, 0.9864924051780617]
          position: [0.9278846671999862, 0.4651083046485232, 0.3628606038935627]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3783170139520183, 0.9256760972145863]
          position: [0.351048250056349, 0.6417019484750655, 0.3628606038935627]
    - primitive_poses:
        - position: [0.7407969904291386, 0.3088070680814031, 0.3628606038935627]
          orientation: [0, 0, 0.2096737638504968, 0.9777714010712145]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.07671198549469326, 0.997053294102909]
          position: [0.7678348554012978, 0.7802667135292265, 0.3628606038935627]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [0.7752265814610143, 1.615183735312409, -0.1871393961064373]
          orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [0.03340181408054317, 1.105579953437794, -0.1871393961064373]
          orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
          position: [1.737811502779732, 0.2139591747048532, -0.1871393961064373]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.9959867353992605, -0.295644607169762, -0.1871393961064373]
          orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2964373951327189, 0.955052286928275]
          position: [0.8856066584301375, 0.6597695640713237, 0.1628606038935627]