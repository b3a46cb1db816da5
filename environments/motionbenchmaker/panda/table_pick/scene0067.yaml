robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
          position: [0.8720746582183724, -0.3437508572283, 0.314288059174247]
    - primitive_poses:
        - position: [0.9582085222190344, 0.09221458426028892, 0.3642880591742469]
          orientation: [0, 0, -0.2540146885251704, 0.9672003608422924]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.6487488725320003, 0.7610025626687852]
          position: [1.275636226668412, -0.5794551371419585, 0.3642880591742469]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [1.001717357642114, -0.6120833844497243, 0.4142880591742469]
          orientation: [0, 0, -0.7899526285233179, 0.6131678764327931]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.7717868253882755, -0.09265731119566317, 0.4142880591742469]
          orientation: [0, 0, -0.135394997291875, 0.9907917009686411]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.5758442039538377, -0.4545344736793541, 0.4142880591742469]
          orientation: [0, 0, -0.5092708973225545, 0.8606062706838012]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.075779805453227, -0.3238161662998709, 0.4142880591742469]
          orientation: [0, 0, -0.8139962622154167, 0.5808701103511272]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.761407389851428, 0.1525943544249314, -0.1357119408257531]
          orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
          position: [0.933413614501079, 0.5053354889429744, -0.1357119408257531]
    - primitive_poses:
        - position: [1.095118580206236, -1.411393887903505, -0.1357119408257531]
          orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.2671248048558867, -1.058652753385462, -0.1357119408257531]
          orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2000086451598908, 0.9797941323876689]
          position: [1.014266097353657, -0.4530291994802654, 0.2142880591742469]
      id: table_top