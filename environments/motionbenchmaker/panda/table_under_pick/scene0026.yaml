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
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
          position: [0.8888238991527432, 0.3263227696833665, 0.2836483213578961]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5461536637333927, 0.837685009768345]
          position: [0.732677744887578, 0.7073709023402833, 0.333648321357896]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.2282271701330061, 0.9736079081504422]
          position: [1.417983903287707, 0.4231216973126948, 0.333648321357896]
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.1692478857049201, 0.9855735148553934]
          position: [1.059149540027201, 0.1740483682194907, 0.3836483213578961]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.6738714394875769, 0.4559866475984482, 0.3836483213578961]
          orientation: [0, 0, -0.6360386039179424, 0.7716572388866153]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.2119349602235321, 0.9772837728290846]
          position: [0.7696757359989524, 0.00376390497377066, 0.3836483213578961]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.039458060460152, 0.4693061927348405, 0.3836483213578961]
          orientation: [0, 0, 0.7621046790674725, 0.6474538270359246]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.3516236517862, 1.247422444836547, -0.166351678642104]
          orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4672840513504458, 1.08025943726271, -0.166351678642104]
          orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.667375999425671, -0.4229968004309881, -0.166351678642104]
          orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
          position: [0.7830363989899163, -0.5901598080048255, -0.166351678642104]
      id: table_leg_right_front
    - primitive_poses:
        - position: [1.067330025388058, 0.3286313184158611, 0.183648321357896]
          orientation: [0, 0, 0.09327498046173267, 0.9956403858923478]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda