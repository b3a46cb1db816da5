name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7472097887254521, 0.5232443634880347, 0.2249409508577962]
          orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.1543448014490356, 0.9880170455339613]
          position: [0.4745023122438442, 0.8056945606669176, 0.2749409508577961]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3888554043013579, 0.9212987976469021]
          position: [1.205177509203833, 0.9312518526314458, 0.2749409508577961]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8180445224420989, 0.5751549002681611]
          position: [1.091280196426584, 0.4734741278592161, 0.3249409508577962]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1123689909237813, 0.9936665486362974]
          position: [0.4864397939699778, 0.676405556930092, 0.3249409508577962]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.6979735710555572, 0.2036859448384473, 0.3249409508577962]
          orientation: [0, 0, 0.7028695696477467, 0.7113187527847072]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.8084423385896691, 0.5885753861449413]
          position: [0.9165227006562759, 0.7899771789442589, 0.3249409508577962]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
          position: [0.8588825714234588, 1.614983854899324, -0.2250590491422039]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.09793582730475021, 1.134400820850954, -0.2250590491422039]
          orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
          position: [1.766650524625935, 0.177640004897319, -0.2250590491422039]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [1.005703780507227, -0.3029430291510509, -0.2250590491422039]
          orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.2779420961692196, 0.9605978300917926]
          position: [0.9322931759653429, 0.6560204128741366, 0.1249409508577961]
      primitives:
        - dimensions: [1.2, 2, 0.04]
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