fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
          position: [-0.002278250466081599, 1.121567006840749, 0.1006261011768025]
      id: Can1
    - primitive_poses:
        - position: [0.2994163645750413, 0.8373370054940162, 0.1006261011768025]
          orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
          position: [0.5180182611930724, 0.5745079704689271, 0.1006261011768025]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
          position: [0.3058603995915273, 1.145467761950235, 0.02062610117680247]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3058603995915273, 1.145467761950235, 0.3206261011768025]
          orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
    - primitive_poses:
        - orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
          position: [0.7900586673359358, 1.020759953400353, 0.1706261011768024]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitive_poses:
        - position: [-0.1783378681528811, 1.270175570500118, 0.1706261011768024]
          orientation: [0, 0, 0.6126109625611652, 0.7903845953394351]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""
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