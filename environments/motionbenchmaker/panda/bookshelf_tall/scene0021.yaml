name: ""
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8900104112435379, -0.9106288302757721, 0.6799999999999999]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
          position: [0.6335624264687483, -0.8821474543676925, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
          position: [0.668408842997396, -0.5676265210789568, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5862969541404338, -1.208863408254582, 0.08000000000000007]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
          position: [0.5383554044180093, -0.9756369767377278, 0.08000000000000007]
    - primitive_poses:
        - position: [0.7269553663497028, -0.5101361554868445, 0.08000000000000007]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9640930152906743, -0.8378826491736664, 0.3800000000000001]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
          position: [0.9942077506125284, -0.5280080393020695, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7572943563155694, -0.4803444697476712, 0.3800000000000001]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
          position: [0.9531621436656681, -0.988767898545176, 0]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9531621436656681, -0.988767898545176, 0.3]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
    - primitive_poses:
        - position: [0.9531621436656681, -0.988767898545176, 0.6000000000000001]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.9531621436656681, -0.988767898545176, 0.9000000000000001]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.5964055180051318, -1.339088765818748, 0.12]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.309918769326204, -0.6384470312716035, 0.12]
          orientation: [0, 0, -0.3868838749889009, 0.9221284440215325]