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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.446452173627481, -0.3093765657118838, -0.4495966796140821]
          orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
      id: Can1
    - id: base
      primitive_poses:
        - position: [0.3725934545935274, -0.3835540934891623, -0.5595966796140822]
          orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - position: [0.6206132381269531, -0.6305079089608665, -0.1995966796140821]
          orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
    - primitive_poses:
        - orientation: [0.1461526750477313, 0.3539212015328827, -0.3525980985485735, 0.8538464496511321]
          position: [0.4434562498887918, -0.4541123264810778, 0.3504033203859179]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
      primitive_poses:
        - position: [0.1245736710601015, -0.1366002780174581, -0.2995966796140822]
          orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
          position: [0.1256396391218231, -0.6315738770225882, -0.1995966796140821]
      id: side_left
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.3816883853664889, 0.924291066967718]
          position: [0.6195472700652317, -0.1355343099557365, -0.1995966796140821]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]