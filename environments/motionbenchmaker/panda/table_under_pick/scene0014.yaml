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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7805690166497943, 0.5479370032266659, 0.3195761918049058]
          orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.04775923328334301, 0.9988588767369428]
          position: [0.5178497320063687, 0.8995072571426036, 0.3695761918049058]
    - primitive_poses:
        - position: [1.306742194835143, 0.7553158736334202, 0.3695761918049058]
          orientation: [0, 0, 0.3507524497834548, 0.9364682156757403]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.047177101385782, 0.4884776157792026, 0.4195761918049058]
          orientation: [0, 0, 0.5490868997298262, 0.8357652640215959]
    - primitive_poses:
        - position: [0.5636631333177724, 0.7514074067717511, 0.4195761918049058]
          orientation: [0, 0, 0.5674750413221413, 0.8233905983653409]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.7607368349219515, 0.2394975196698547, 0.4195761918049058]
          orientation: [0, 0, 0.549866545782206, 0.8352525257845947]
    - primitive_poses:
        - orientation: [0, 0, -0.03365440008936795, 0.999433530233314]
          position: [0.8520263075345837, 0.7043991748537237, 0.4195761918049058]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.082228772303922, 1.561693087522392, -0.1304238081950942]
          orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [0.244317072540354, 1.23320567010838, -0.1304238081950942]
          orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.702705005197057, -0.02102901203101451, -0.1304238081950942]
          orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [0.8647933054334889, -0.3495164294450271, -0.1304238081950942]
          orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
    - primitive_poses:
        - orientation: [0, 0, 0.1857242583276373, 0.9826019030455055]
          position: [0.9735110388687058, 0.6060883290386827, 0.2195761918049057]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top