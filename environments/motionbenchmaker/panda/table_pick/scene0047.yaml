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
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
          position: [0.5039727087705115, 0.8089810809366447, 0.2952458174145044]
    - primitive_poses:
        - position: [0.1601973913762809, 0.921951980847736, 0.3452458174145043]
          orientation: [0, 0, 0.6690417502004148, 0.7432248223039686]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1354206052433677, 0.9907882012193726]
          position: [0.8951936847851274, 1.20469897162146, 0.3452458174145043]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.8199418925924257, 0.8821036712906372, 0.3952458174145044]
          orientation: [0, 0, 0.3985530382068544, 0.9171452860567325]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.7763794946587829, 0.6302657219565195]
          position: [0.1938300808906245, 0.7249466656008685, 0.3952458174145044]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.5304081536983509, 0.5171070112111866, 0.3952458174145044]
          orientation: [0, 0, 0.3394847087879878, 0.9406115736578703]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.6490769125249697, 0.7607227889494653]
          position: [0.5159181729436053, 1.146728738512356, 0.3952458174145044]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
          position: [0.2590694227672894, 1.864348309229148, -0.1547541825854956]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3295222990714942, 1.1834960602185, -0.1547541825854956]
          orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.545123670898511, 0.75256394575589, -0.1547541825854956]
          orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.956531949059728, 0.07171169674524269, -0.1547541825854956]
          orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.6078006859135087, 0.9680300029871952, 0.1952458174145043]
          orientation: [0, 0, 0.4159382153378716, 0.9093928749564438]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]