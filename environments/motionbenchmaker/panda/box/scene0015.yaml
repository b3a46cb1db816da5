fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
          position: [0.6442072828622891, -0.06813888562717652, -0.3733303042948157]
    - primitive_poses:
        - position: [0.6458670012853829, 0.07273569821827056, -0.4833303042948158]
          orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [0.9958427130268346, 0.06861244815742289, -0.1233303042948157]
          orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0.002255521611111041, 0.3829043404563977, -0.00544151950043499, 0.9237692182290116]
          position: [0.7458600617829405, 0.07155762677231409, 0.4266696957051843]
    - primitive_poses:
        - position: [0.2958912895439312, 0.07685894827911822, -0.2233303042948158]
          orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.6417437512245352, -0.2772400135231812, -0.1233303042948157]
          orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.6499902513462306, 0.4227114099597222, -0.1233303042948157]
          orientation: [0, 0, -0.005890459422812724, 0.9999826510934018]
      id: side_right