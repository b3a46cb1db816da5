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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
          position: [0.5019585624483625, -0.3143225514078262, -0.4093561340688565]
      id: Can1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.490202829122756, -0.3337852936553508, -0.5193561340688566]
          orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
    - primitive_poses:
        - orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
          position: [0.7897937523197257, -0.5147418595433759, -0.1593561340688565]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.5758002357504616, -0.385487169623358, 0.3906438659311435]
          orientation: [0.1027550502251891, 0.3688661287937752, -0.2478999122926234, 0.8899015744267579]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
          position: [0.190611905925786, -0.1528287277673254, -0.2593561340688566]
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.3092462632347306, -0.6333762168523206, -0.1593561340688565]
          orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
    - primitive_poses:
        - orientation: [0, 0, -0.2683523185319469, 0.9633208360346663]
          position: [0.6711593950107813, -0.03419437045838085, -0.1593561340688565]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box