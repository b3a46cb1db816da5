name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4220093144486241, -1.150122267760959, 0.6799999999999999]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
      id: Can1
    - primitive_poses:
        - position: [0.2843594017731061, -0.9879310907212274, 0.6799999999999999]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
          position: [0.4077372732078643, -0.7286636530472679, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7020030692123442, -1.045992560626351, 0.08000000000000007]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4997137620105928, -0.9078407812762392, 0.08000000000000007]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2789472979697996, -0.7765606585170158, 0.08000000000000007]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7698075467580145, -1.02077606822564, 0.3800000000000001]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4271141777789762, -0.9348405743627389, 0.3800000000000001]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4200625763663327, -0.7240798714935699, 0.3800000000000001]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5213326410066871, -1.21987550915668, 0]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5213326410066871, -1.21987550915668, 0.3]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5213326410066871, -1.21987550915668, 0.6000000000000001]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5213326410066871, -1.21987550915668, 0.9000000000000001]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.05269217293864023, -1.39416294900523, 0.12]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9899731090747339, -1.045588069308129, 0.12]
          orientation: [0, 0, -0.5707123269664409, 0.8211500714537814]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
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