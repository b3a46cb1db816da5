name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6277935043310994, -0.04284123045101826, -0.3787082006325041]
          orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
          position: [0.6194851222390502, 0.03599322640455144, -0.4887082006325042]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [0.9675574229622468, 0.0726766486721168, -0.1287082006325041]
          orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
    - primitive_poses:
        - position: [0.7189343510171063, 0.0464742041952844, 0.4212917993674959]
          orientation: [-0.02009409476933034, 0.3823833791804874, 0.04847765944350192, 0.922512382148225]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
          position: [0.2714128215158535, -0.0006901958630139357, -0.2287082006325042]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.6561685445066155, -0.3120790743186453, -0.1287082006325041]
          orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.05247719609238834, 0.9986221226721753]
          position: [0.5828016999714848, 0.3840655271277482, -0.1287082006325041]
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