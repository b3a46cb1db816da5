robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
          position: [0.8986350034966425, -0.2703863795573416, 0.3581504152698819]
      id: Can1
    - primitive_poses:
        - position: [1.049248331833781, 0.1064710985983637, 0.4081504152698818]
          orientation: [0, 0, -0.2140453024271835, 0.9768237346158495]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4257502387861267, 0.9048407230963669]
          position: [1.373518035714494, -0.4627890633483358, 0.4081504152698818]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1616192682021873, 0.9868531867232275]
          position: [1.056975659879816, -0.5304621875107891, 0.4581504152698819]
    - primitive_poses:
        - position: [0.7896637267914596, 0.02318016504232297, 0.4581504152698819]
          orientation: [0, 0, -0.223019607479859, 0.9748139590093741]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2175988883724581, 0.9760382798738328]
          position: [0.7408625094580635, -0.4204194323744028, 0.4581504152698819]
    - primitive_poses:
        - position: [1.211216057498426, -0.29327017220268, 0.4581504152698819]
          orientation: [0, 0, 0.4074731187121403, 0.9132172017253081]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
          position: [1.854968988498641, 0.1668494186647901, -0.09184958473011814]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [1.041795656528373, 0.552529509118489, -0.09184958473011814]
          orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
          position: [1.126462150974988, -1.369144652834604, -0.09184958473011814]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.3132888190047203, -0.9834645623809051, -0.09184958473011814]
          orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2196293190680513, 0.9755833958230861]
          position: [1.084128903751681, -0.4083075718580575, 0.2581504152698818]