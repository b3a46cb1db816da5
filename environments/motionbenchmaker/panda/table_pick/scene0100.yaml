robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.701976011948425, 0.6043129642803425, 0.2062901670076577]
          orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
    - primitive_poses:
        - orientation: [0, 0, 0.385419710445449, 0.9227413759012577]
          position: [0.540306261259867, 0.8414897200528902, 0.2562901670076576]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.003289447487527204, 0.9999945897529781]
          position: [1.166889802693717, 0.8804886310899949, 0.2562901670076576]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitive_poses:
        - position: [1.077581253114847, 0.4589830587271105, 0.3062901670076577]
          orientation: [0, 0, 0.1694553723956307, 0.985537861660453]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.4490826185119677, 0.7001766998792557, 0.3062901670076577]
          orientation: [0, 0, 0.8676238416747024, 0.4972211473354998]
    - primitive_poses:
        - position: [0.7046305445392772, 0.2882262564349127, 0.3062901670076577]
          orientation: [0, 0, 0.7490631548238367, 0.6624985962893514]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.06632424163372359, 0.9977981233554768]
          position: [0.8339255391976925, 0.80839369757313, 0.3062901670076577]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8097392941678023, 1.649436492483446, -0.2437098329923424]
          orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
          position: [0.05458103177372402, 1.15980806322514, -0.2437098329923424]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.734592993877937, 0.2230264412946321, -0.2437098329923424]
          orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
          position: [0.9794347314838584, -0.2666019879636744, -0.2437098329923424]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.2836681723480621, 0.9589225036449557]
          position: [0.8945870128258304, 0.691417252259886, 0.1062901670076576]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
name: ""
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