name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
          position: [0.8177362731020412, -0.9135425046243248, 0.6799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
          position: [0.8233527593375208, -0.5985706349113126, 0.6799999999999999]
    - primitive_poses:
        - position: [0.7969687256603555, -0.3211562086700159, 0.6799999999999999]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitive_poses:
        - position: [0.6920455026765644, -1.061059608035693, 0.08000000000000007]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.001991736828495, -0.3889108132185046, 0.08000000000000007]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6413868272211279, -0.503755065557478, 0.08000000000000007]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
    - primitive_poses:
        - position: [0.8882491483556635, -0.8307849952589984, 0.3800000000000001]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
          position: [0.7274406113660117, -0.7111380271138166, 0.3800000000000001]
    - primitive_poses:
        - position: [0.4652986158406589, -0.7104211779522372, 0.3800000000000001]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9841049537152576, -0.8724737670227319, 0]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
          position: [0.9841049537152576, -0.8724737670227319, 0.3]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9841049537152576, -0.8724737670227319, 0.6000000000000001]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9841049537152576, -0.8724737670227319, 0.9000000000000001]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
          position: [0.6598297875454172, -1.253059653000552, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.308380119885098, -0.4918878810449117, 0.12]
          orientation: [0, 0, -0.3455634732175549, 0.9383953782802962]
robot_model_name: panda