robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
          position: [1.108234256707683, 0.2936812985074634, 0.4600360537858272]
      id: Can1
    - primitive_poses:
        - position: [0.8967289519530228, 0.274546551713309, 0.4600360537858272]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - position: [0.5550234091778522, 0.5369230380992659, 0.4600360537858272]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.15390334625606, 0.4331577882240428, 0.3800360537858272]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.15390334625606, 0.4331577882240428, 0.6800360537858272]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
    - primitive_poses:
        - position: [1.363793816097772, -0.02065493820573164, 0.5300360537858271]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
      id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
    - primitive_poses:
        - position: [0.9440128764143477, 0.8869705146538173, 0.5300360537858271]
          orientation: [0, 0, 0.2149122462081338, 0.9766333633609772]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world