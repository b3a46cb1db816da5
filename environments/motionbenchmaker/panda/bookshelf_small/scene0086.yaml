fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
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
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8976663300959243, -0.5941578478668457, 0.03356613464465857]
          orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7204615030100014, -0.4820199754489446, 0.03356613464465857]
          orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
    - primitive_poses:
        - position: [0.6447288831527044, 0.01345931314947982, 0.03356613464465857]
          orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
          position: [1.083906628155815, -0.2813706613420121, -0.0464338653553415]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
          position: [1.083906628155815, -0.2813706613420121, 0.2535661346446585]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
          position: [0.9559609614169027, -0.7647234376480299, 0.1035661346446584]
    - primitive_poses:
        - position: [1.211852294894726, 0.2019821149640058, 0.1035661346446584]
          orientation: [0, 0, -0.1290241205898423, 0.9916414555200977]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]