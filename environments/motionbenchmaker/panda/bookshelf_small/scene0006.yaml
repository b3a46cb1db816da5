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
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9994961703805763, -0.4905523566982998, 0.06667428437711315]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
    - primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.8319348442092126, -0.3742194999170518, 0.06667428437711315]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.7864023295397076, 0.02374998557558053, 0.06667428437711315]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [1.140411118842497, -0.4168556019671829, -0.01332571562288692]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - position: [1.140411118842497, -0.4168556019671829, 0.2866742843771131]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
    - primitive_poses:
        - position: [0.9416262271707388, -0.875641572592972, 0.136674284377113]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitive_poses:
        - position: [1.339196010514255, 0.0419303686586063, 0.136674284377113]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_right
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""