name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3877921314407993, -1.155979930441608, 0.02114426905475453]
          orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
          position: [0.423464633194771, -0.9478973313962122, 0.02114426905475453]
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
          position: [0.05108627337969381, -0.8040751112170735, 0.02114426905475453]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
          position: [0.2143835264523687, -1.284520966045919, -0.05885573094524554]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
          position: [0.2143835264523687, -1.284520966045919, 0.2411442690547545]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - id: side_left
      primitive_poses:
        - position: [-0.279529374377551, -1.362303010206342, 0.09114426905475437]
          orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.6497830067334613, 0.7601197564597454]
          position: [0.7082964272822884, -1.206738921885496, 0.09114426905475437]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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