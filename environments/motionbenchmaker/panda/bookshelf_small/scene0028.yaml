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
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
          position: [1.16995198617468, 0.2839919196743003, 0.1350654640887266]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.016481076994461, 0.02565041729180281, 0.1350654640887266]
          orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7507360537416958, 0.3441552609344936, 0.1350654640887266]
          orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
      id: Can3
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
          position: [1.268438018700548, 0.3014116986149826, 0.05506546408872656]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - position: [1.268438018700548, 0.3014116986149826, 0.3550654640887266]
          orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
          position: [1.363962655296125, -0.1893785252111271, 0.2050654640887265]
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_right
      primitive_poses:
        - position: [1.17291338210497, 0.7922019224410923, 0.2050654640887265]
          orientation: [0, 0, 0.09596757876434261, 0.9953844603097387]
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]