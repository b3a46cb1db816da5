world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
          position: [0.5778214165957078, 0.04267416243950333, -0.4161435481828676]
      id: Can1
    - primitive_poses:
        - position: [0.5783949609227089, 0.0511181710104017, -0.5261435481828677]
          orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitive_poses:
        - orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
          position: [0.9275903699999664, 0.02739969130855863, -0.1661435481828676]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.6781650778019254, 0.04434146252416082, 0.3838564518171325]
          orientation: [0.01298184347010266, 0.3826908583415665, -0.03131912106103096, 0.9232541856595492]
    - id: side_front
      primitive_poses:
        - position: [0.2291995518454513, 0.0748366507122448, -0.2661435481828677]
          orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
          position: [0.5546764812208659, -0.2980772380668558, -0.1661435481828676]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.03390303237053818, 0.9994251269585342]
          position: [0.602113440624552, 0.4003135800876593, -0.1661435481828676]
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda