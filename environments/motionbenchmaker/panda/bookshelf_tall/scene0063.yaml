name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9332781515418753, 0.8850453816049716, 0.6799999999999999]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.7643952322604641, 0.7599274138117181, 0.6799999999999999]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.5913248675932844, 0.6378030335763346, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.9255361324696656, 0.8905801193345968, 0.08000000000000007]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8499149996278395, 0.6987896823411224, 0.08000000000000007]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.870891613954306, 0.4379419114838917, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7140760675686854, 1.04175205376157, 0.3800000000000001]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
    - primitive_poses:
        - position: [0.6665850650269401, 0.8298515018150083, 0.3800000000000001]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.7870453971865352, 0.4978832284843506, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.8133283966847831, 1.093722807723676, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.8133283966847831, 1.093722807723676, 0.3]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.8133283966847831, 1.093722807723676, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.8133283966847831, 1.093722807723676, 0.9000000000000001]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.220077709771004, 0.8029393895171221, 0.12]
          orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4574019914620468, 0.889260039699611]
          position: [0.4065790835985622, 1.384506225930229, 0.12]