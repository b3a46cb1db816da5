robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
          position: [0.9882701817633691, 0.6126595469364828, 0.6799999999999999]
    - primitive_poses:
        - position: [0.7503052358994619, 0.6619056752421004, 0.6799999999999999]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - position: [0.5717961997455796, 0.570533544246242, 0.6799999999999999]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.016873111280414, 0.5450111974414371, 0.08000000000000007]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [0.976904067706204, 0.125980256830086, 0.08000000000000007]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8205592211616446, -0.01781205875114666, 0.08000000000000007]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.021894156906606, 0.5331359995128895, 0.3800000000000001]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.004604094060789, 0.06046734974340856, 0.3800000000000001]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7915928295793112, 0.05069590929472562, 0.3800000000000001]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.139246252424577, 0.5123689159527045, 0]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.139246252424577, 0.5123689159527045, 0.3]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.139246252424577, 0.5123689159527045, 0.6000000000000001]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.139246252424577, 0.5123689159527045, 0.9000000000000001]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.333965045706692, 0.05184248724013116, 0.12]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9445274591424619, 0.9728953446652778, 0.12]
          orientation: [0, 0, 0.1986795693759844, 0.9800645023224611]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world