world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2605724491346117, 0.9654542965630171]
          position: [0.46709362249409, 0.3758101431391079, -0.4144063822927342]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.2605724491346118, 0.9654542965630171]
          position: [0.490707938866771, 0.3352498170370501, -0.5244063822927343]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.2605724491346118, 0.9654542965630171]
          position: [0.793179337993164, 0.5113493704451214, -0.1644063822927342]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - orientation: [-0.09977605278241723, 0.3696830542630368, 0.240712983736171, 0.8918724337834097]
          position: [0.5771283386171691, 0.3855639751536419, 0.3855936177072658]
      id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.188236539740378, 0.1591502636289787, -0.2644063822927343]
          orientation: [0, 0, 0.2605724491346118, 0.9654542965630171]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2605724491346118, 0.9654542965630171]
          position: [0.6668074922748424, 0.03277841791065703, -0.1644063822927342]
      id: side_left
    - primitive_poses:
        - position: [0.3146083854586996, 0.6377212161634431, -0.1644063822927342]
          orientation: [0, 0, 0.2605724491346118, 0.9654542965630171]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]