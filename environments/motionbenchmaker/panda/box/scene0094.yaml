robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6888806704291559, 0.7248747629136202]
          position: [0.05103301680968145, -0.6401283414579966, -0.3811945804563734]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.6888806704291557, 0.7248747629136202]
          position: [0.06198158901744235, -0.6395704804233895, -0.4911945804563735]
    - primitive_poses:
        - position: [0.07979198435379625, -0.9891170292805663, -0.1311945804563735]
          orientation: [0, 0, -0.6888806704291557, 0.7248747629136202]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - position: [0.06707027339925775, -0.7394409229540114, 0.4188054195436266]
          orientation: [0.2637799750579867, 0.277562508412961, -0.6363777988344117, 0.6696286103748719]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.04417119368108845, -0.2900239315662126, -0.2311945804563736]
          orientation: [0, 0, -0.6888806704291557, 0.7248747629136202]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6888806704291557, 0.7248747629136202]
          position: [-0.2875649598397346, -0.6573808757597434, -0.1311945804563735]
      id: side_left
    - primitive_poses:
        - position: [0.4115281378746193, -0.6217600850870356, -0.1311945804563735]
          orientation: [0, 0, -0.6888806704291557, 0.7248747629136202]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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