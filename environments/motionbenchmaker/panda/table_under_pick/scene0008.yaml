robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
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
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.8966298929098047, -0.1597042271266544, 0.399515801960347]
          orientation: [0, 0, -0.1811861337213121, 0.9834488217223726]
    - primitive_poses:
        - position: [1.041445870375887, 0.1806538057971067, 0.4495158019603469]
          orientation: [0, 0, 0.2397414341289438, 0.9708367755507603]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.02957089328694944, 0.9995626855131258]
          position: [1.318877144473011, -0.3738247799149638, 0.4495158019603469]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.01518145137932262, 0.9998847551263181]
          position: [1.070504752801295, -0.3569952049893212, 0.499515801960347]
    - primitive_poses:
        - orientation: [0, 0, 0.467893432734144, 0.8837848921566034]
          position: [0.8252524828018645, 0.134358405889336, 0.499515801960347]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.3100267004592868, 0.9507278501244864]
          position: [0.6629686741916031, -0.2106470446250314, 0.499515801960347]
      id: Object4
    - primitive_poses:
        - position: [1.310899601735625, -0.03016007391424946, 0.499515801960347]
          orientation: [0, 0, -0.4778145515082068, 0.878460730122304]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.84797984347401, 0.3890060888903716, -0.05048419803965309]
          orientation: [0, 0, -0.1811861337213121, 0.9834488217223725]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.007070990569188, 0.7097432103875534, -0.05048419803965309]
          orientation: [0, 0, -0.1811861337213121, 0.9834488217223725]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.1811861337213121, 0.9834488217223725]
          position: [1.242143058423777, -1.199377299929846, -0.05048419803965309]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.4012342055189561, -0.8786401784326643, -0.05048419803965309]
          orientation: [0, 0, -0.1811861337213121, 0.9834488217223725]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.124607024496483, -0.2448170447711464, 0.2995158019603469]
          orientation: [0, 0, -0.1811861337213121, 0.9834488217223725]