name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [0.9254815837917529, -0.8610542275068006, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [0.977149806228226, -0.4754392368794916, 0.6799999999999999]
    - primitive_poses:
        - position: [0.5284667895640335, -0.717365095540021, 0.6799999999999999]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9103128832764701, -0.8800788215521016, 0.08000000000000007]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7809615058575841, -0.7214987307186994, 0.08000000000000007]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
    - primitive_poses:
        - position: [0.6845863894797164, -0.5215597918544347, 0.08000000000000007]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [1.184384763799894, -0.5363376908641417, 0.3800000000000001]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.076463539807782, -0.3508798876741595, 0.3800000000000001]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [0.551750206294747, -0.6881630191430942, 0.3800000000000001]
    - primitive_poses:
        - position: [1.055133533919059, -0.8588510036213129, 0]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [1.055133533919059, -0.8588510036213129, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [1.055133533919059, -0.8588510036213129, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.055133533919059, -0.8588510036213129, 0.9000000000000001]
          orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [0.7434251489866373, -1.249795862601222, 0.12]
    - primitive_poses:
        - orientation: [0, 0, -0.3302349784927253, 0.9438987546235609]
          position: [1.366841918851481, -0.4679061446414037, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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