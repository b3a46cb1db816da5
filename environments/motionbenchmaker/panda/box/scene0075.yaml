name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.03208038254789174, -0.6361604062696806, -0.3762180453860737]
          orientation: [0, 0, -0.5887851584349241, 0.8082895750946941]
    - id: base
      primitive_poses:
        - position: [0.1149079048515892, -0.6094743901351867, -0.4862180453860738]
          orientation: [0, 0, -0.5887851584349242, 0.8082895750946941]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.222240330896322, -0.9426106240085854, -0.1262180453860737]
          orientation: [0, 0, -0.5887851584349242, 0.8082895750946941]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0.2254523041120067, 0.3095029561872946, -0.5439110417741361, 0.7466859830732641]
          position: [0.1455743122929414, -0.7046561712418721, 0.4237819546139263]
    - primitive_poses:
        - orientation: [0, 0, -0.5887851584349242, 0.8082895750946941]
          position: [0.007575478806856301, -0.2763381562617878, -0.2262180453860738]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [-0.2182283290218097, -0.7168068161799196, -0.1262180453860737]
          orientation: [0, 0, -0.5887851584349242, 0.8082895750946941]
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [0.4480441387249881, -0.5021419640904538, -0.1262180453860737]
          orientation: [0, 0, -0.5887851584349242, 0.8082895750946941]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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