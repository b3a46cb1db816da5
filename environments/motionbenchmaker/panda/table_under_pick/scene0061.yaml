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
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
          position: [0.5718052902364021, 0.753163747721234, 0.3187647566904485]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.1365788963326182, 0.9123549343894964, 0.3687647566904484]
          orientation: [0, 0, 0.2781712539133523, 0.960531495317188]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.2350046016082905, 0.9719942578137634]
          position: [1.011815006182772, 1.120705693784287, 0.3687647566904484]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.9111760620053316, 0.4120172132671838]
          position: [0.8373080422121413, 0.8426314002144595, 0.4187647566904484]
    - primitive_poses:
        - position: [0.2655811752090862, 0.693605451703486, 0.4187647566904484]
          orientation: [0, 0, -0.08415365605507906, 0.996452789735953]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - position: [0.5839819389204843, 0.4321024334628388, 0.4187647566904484]
          orientation: [0, 0, 0.4347452116933141, 0.9005534969726871]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [0.4973407440906132, 1.012905612400877, 0.4187647566904484]
          orientation: [0, 0, 0.3374552606929808, 0.9413415676738345]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
          position: [0.4154538111775311, 1.802274265356895, -0.1312352433095516]
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.2246225656071097, 1.169579843157484, -0.1312352433095516]
          orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.610543275331974, 0.5932411092081296, -0.1312352433095516]
          orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
          position: [0.9704668985473334, -0.0394533129912816, -0.1312352433095516]
    - primitive_poses:
        - orientation: [0, 0, 0.3800026485400093, 0.9249853983185778]
          position: [0.6929603548624323, 0.8814104761828069, 0.2187647566904484]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
name: ""