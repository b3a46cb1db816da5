robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9774329306820838, 0.7453239170047777, 0.6799999999999999]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.054929527086245, 0.3511741449644282, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [0.7072237358516901, 0.446442049074317, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [0.7370396506633549, 1.022022082135653, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.056224018121702, 0.3496841561666492, 0.08000000000000007]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8510646502101908, 0.2808778657883132, 0.08000000000000007]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.040895542422295, 0.6722769989646334, 0.3800000000000001]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.116798579856339, 0.2799614497570723, 0.3800000000000001]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7461525218938558, 0.4016341257089032, 0.3800000000000001]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.07532046425945, 0.7851278346286719, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.07532046425945, 0.7851278346286719, 0.3]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.07532046425945, 0.7851278346286719, 0.6000000000000001]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.07532046425945, 0.7851278346286719, 0.9000000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
          position: [1.403243701899383, 0.4076806857246913, 0.12]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.7473972266195161, 1.162574983532652, 0.12]
          orientation: [0, 0, 0.3500754934239463, 0.9367214895068761]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box