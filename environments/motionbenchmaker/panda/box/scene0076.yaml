name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.2249888935866348, 0.5053563362537, -0.3702947022695117]
          orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
          position: [0.1950619015198373, 0.518796269603422, -0.4802947022695118]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitive_poses:
        - position: [0.3384480610981124, 0.8380773514754823, -0.1202947022695116]
          orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [-0.2080312166764453, 0.3214713582983794, 0.5018820997624945, 0.775560143779902]
          position: [0.2360293756850588, 0.6100194358525821, 0.4297052977304884]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
          position: [0.05167574194156213, 0.1995151877313614, -0.2202947022695117]
      id: side_front
    - id: side_left
      primitive_poses:
        - position: [0.5143429833918978, 0.3754101100251468, -0.1202947022695116]
          orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.5432887162217642, 0.8395459313379509]
          position: [-0.1242191803522232, 0.6621824291816971, -0.1202947022695116]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box