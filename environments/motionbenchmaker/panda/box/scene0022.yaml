world:
  collision_objects:
    - primitive_poses:
        - position: [0.1549604856475412, 0.5742472323623615, -0.4206747244681444]
          orientation: [0, 0, 0.697822045156462, 0.7162711730159553]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.6978220451564621, 0.7162711730159553]
          position: [0.07558913830257363, 0.576318639549916, -0.5306747244681445]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6978220451564621, 0.7162711730159553]
          position: [0.08472021360813045, 0.9261995099383443, -0.1706747244681443]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [-0.2672037256490487, 0.274268099343243, 0.6446377088765558, 0.6616807409742992]
          position: [0.07819801696130416, 0.6762846025180385, 0.3793252755318557]
    - primitive_poses:
        - orientation: [0, 0, 0.6978220451564621, 0.7162711730159553]
          position: [0.06645806299701683, 0.2264377691614877, -0.2706747244681444]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.425470008691002, 0.5671875642443592, -0.1706747244681443]
          orientation: [0, 0, 0.6978220451564621, 0.7162711730159553]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [-0.2742917320858548, 0.5854497148554728, -0.1706747244681443]
          orientation: [0, 0, 0.6978220451564621, 0.7162711730159553]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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