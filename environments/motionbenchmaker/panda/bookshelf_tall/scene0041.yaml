name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
        - orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
          position: [1.24180353533805, 0.2640899271679826, 0.6799999999999999]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
          position: [1.002865974591714, 0.471482118640725, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
          position: [0.8846157717356784, -0.01727636210666433, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [1.214600700182137, 0.4210017389030253, 0.08000000000000007]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [1.029887448525657, 0.3156164374929825, 0.08000000000000007]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8134486656447021, 0.3932308327747362, 0.08000000000000007]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.240944170420381, 0.2690469290907658, 0.3800000000000001]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.119298517117012, -0.2001258622130811, 0.3800000000000001]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.791339475051318, 0.5207614056771401, 0.3800000000000001]
          orientation: [0, 0, 0.08572350656501054, 0.9963189652025091]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.348978828497, 0.2313053132778451, 0]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.348978828497, 0.2313053132778451, 0.3]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.348978828497, 0.2313053132778451, 0.6000000000000001]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.348978828497, 0.2313053132778451, 0.9000000000000001]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.434386783851382, -0.2613461671443534, 0.12]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.263570873142618, 0.7239567937000437, 0.12]
          orientation: [0, 0, 0.08572350656501056, 0.9963189652025092]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]