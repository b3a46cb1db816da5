world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.5886610873091359, 0.8083799380786399]
          position: [0.2069844380997936, 0.5426269465060705, -0.4049224782653948]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.588661087309136, 0.8083799380786399]
          position: [0.1120281243739223, 0.5732528898206503, -0.5149224782653949]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitive_poses:
        - position: [0.2194628113755403, 0.9063561591364351, -0.1549224782653948]
          orientation: [0, 0, 0.588661087309136, 0.8083799380786399]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [-0.2254047959152018, 0.3095375571663532, 0.5437964266988157, 0.7467694590645177]
          position: [0.1427237492315275, 0.6684252524823031, 0.3950775217346052]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
      primitive_poses:
        - orientation: [0, 0, 0.588661087309136, 0.8083799380786399]
          position: [0.004593437372304332, 0.2401496205048653, -0.2549224782653949]
    - primitive_poses:
        - orientation: [0, 0, 0.588661087309136, 0.8083799380786399]
          position: [0.4451313936897072, 0.4658182028190322, -0.1549224782653948]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [-0.2210751449418626, 0.6806875768222683, -0.1549224782653948]
          orientation: [0, 0, 0.588661087309136, 0.8083799380786399]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]