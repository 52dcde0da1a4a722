format: avlogs-manifest/1
name: demo
seed: 0
root: flights
classes: [pen, box, circle, rectangle, mug]
flights:
- id: demo-pen-00-free0
  path: free/demo-pen-00-free0.mcap
  label: pen
  instance: pen-00
  kind: free-flight
  split: train
  seed: 2610853492
  params:
    instance_index: 0
    instance_seed: 2968811710
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7b18593776373ad444eacff8943e593804d85febbd86a549d8fea9a10c27a7ac
- id: demo-pen-00-flown0
  path: flown/demo-pen-00-flown0.mcap
  label: pen
  instance: pen-00
  kind: free-flight
  split: train
  seed: 2730710697
  params:
    instance_index: 0
    instance_seed: 2968811710
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ad6b2571e158c49240f4a53fd909854900387f5f73779fdf1ad0b2044090b12b
- id: demo-pen-01-free0
  path: free/demo-pen-01-free0.mcap
  label: pen
  instance: pen-01
  kind: free-flight
  split: train
  seed: 3849572249
  params:
    instance_index: 1
    instance_seed: 3831201730
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bbe33fde66e936ee64efdbf95666a17441a915acfbd686e5d4fd362914dcb353
- id: demo-pen-01-flown0
  path: flown/demo-pen-01-flown0.mcap
  label: pen
  instance: pen-01
  kind: free-flight
  split: train
  seed: 1264950383
  params:
    instance_index: 1
    instance_seed: 3831201730
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 11ffa7d5297275c6d9d0cf3339cabf1d2adeee97dc230e47a613a543a6b7194a
- id: demo-pen-02-free0
  path: free/demo-pen-02-free0.mcap
  label: pen
  instance: pen-02
  kind: free-flight
  split: train
  seed: 145546562
  params:
    instance_index: 2
    instance_seed: 2926792190
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5e26543f8e6197b5b88f4aa5bcd839c6ec0e8300f50eee4b55f48bcb5216d83c
- id: demo-pen-02-flown0
  path: flown/demo-pen-02-flown0.mcap
  label: pen
  instance: pen-02
  kind: free-flight
  split: train
  seed: 1267861225
  params:
    instance_index: 2
    instance_seed: 2926792190
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 84e6927aaac19bb68a47428a7540fa4767698aae18b66d2d6ab6368ab33ca281
- id: demo-pen-03-free0
  path: free/demo-pen-03-free0.mcap
  label: pen
  instance: pen-03
  kind: free-flight
  split: train
  seed: 3056973862
  params:
    instance_index: 3
    instance_seed: 198478470
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 13fc6d5bc798c8f713da81a3dc88a2fc6418d80f3d6f312577ab2c795825de91
- id: demo-pen-03-flown0
  path: flown/demo-pen-03-flown0.mcap
  label: pen
  instance: pen-03
  kind: free-flight
  split: train
  seed: 2878920023
  params:
    instance_index: 3
    instance_seed: 198478470
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d97c04914f11349e368fe31fda9c991f0da604e0e82f2c0ed50885e851c13d43
- id: demo-pen-04-free0
  path: free/demo-pen-04-free0.mcap
  label: pen
  instance: pen-04
  kind: free-flight
  split: train
  seed: 324341247
  params:
    instance_index: 4
    instance_seed: 53917133
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c2a37cf3b15737770ebde37a285e23b01428cd8d0b3b24487bb3dc0a81514103
- id: demo-pen-04-flown0
  path: flown/demo-pen-04-flown0.mcap
  label: pen
  instance: pen-04
  kind: free-flight
  split: train
  seed: 2985145393
  params:
    instance_index: 4
    instance_seed: 53917133
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0822ced8dc52892909afe615579469e08133ed62a0038b6aa77236dc4e212869
- id: demo-pen-05-free0
  path: free/demo-pen-05-free0.mcap
  label: pen
  instance: pen-05
  kind: free-flight
  split: train
  seed: 998877570
  params:
    instance_index: 5
    instance_seed: 1387925762
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e3f6b35b0a2e5abf5ae88239bf464e782422481aacb3f244f6fff08474802ab6
- id: demo-pen-05-flown0
  path: flown/demo-pen-05-flown0.mcap
  label: pen
  instance: pen-05
  kind: free-flight
  split: train
  seed: 2908931513
  params:
    instance_index: 5
    instance_seed: 1387925762
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 24cb6e0007859ca9b5175b108ff060e2d4e8b2abff2bd96feddb9f4d249637ed
- id: demo-pen-06-free0
  path: free/demo-pen-06-free0.mcap
  label: pen
  instance: pen-06
  kind: free-flight
  split: train
  seed: 4085968735
  params:
    instance_index: 6
    instance_seed: 3226724236
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b492e2699cc79cb6128b4fe774b15dfb381b55d2f58509562309026aa4c6fc6c
- id: demo-pen-06-flown0
  path: flown/demo-pen-06-flown0.mcap
  label: pen
  instance: pen-06
  kind: free-flight
  split: train
  seed: 2666932582
  params:
    instance_index: 6
    instance_seed: 3226724236
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 90b1fb8842c3f4ce7524ab9eeb87924e2fa3f653e827249c4d7f2ef190bb7734
- id: demo-pen-07-free0
  path: free/demo-pen-07-free0.mcap
  label: pen
  instance: pen-07
  kind: free-flight
  split: train
  seed: 1536972141
  params:
    instance_index: 7
    instance_seed: 3185474749
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8cdc8f01de350455057895ef8d213089ffb80d9b3831e27c99b9f5329480892b
- id: demo-pen-07-flown0
  path: flown/demo-pen-07-flown0.mcap
  label: pen
  instance: pen-07
  kind: free-flight
  split: train
  seed: 4177254900
  params:
    instance_index: 7
    instance_seed: 3185474749
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0ede4035d058bc8bffd2992c6bb08dc208697648309a5c945482347b906638bd
- id: demo-pen-08-free0
  path: free/demo-pen-08-free0.mcap
  label: pen
  instance: pen-08
  kind: free-flight
  split: train
  seed: 1782524567
  params:
    instance_index: 8
    instance_seed: 2012181747
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27fb3646606b5a1edd2e4e97d30cd66ba9d16c7b9d9a1ca7e0a40f1c7e5d6329
- id: demo-pen-08-flown0
  path: flown/demo-pen-08-flown0.mcap
  label: pen
  instance: pen-08
  kind: free-flight
  split: train
  seed: 2673837056
  params:
    instance_index: 8
    instance_seed: 2012181747
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6a4763546b9d73f50570d97982475043d8f2fbc273114f618a588268663f2ed0
- id: demo-pen-09-free0
  path: free/demo-pen-09-free0.mcap
  label: pen
  instance: pen-09
  kind: free-flight
  split: train
  seed: 678987205
  params:
    instance_index: 9
    instance_seed: 2790678941
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 136aa2fae23b0ff0994824a06216b08929fad60c16e54b4d644b18c84986e18b
- id: demo-pen-09-flown0
  path: flown/demo-pen-09-flown0.mcap
  label: pen
  instance: pen-09
  kind: free-flight
  split: train
  seed: 530291684
  params:
    instance_index: 9
    instance_seed: 2790678941
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 101123bd46e1ea1aff1c6d32e501ba2c5d0fed7fe51bf09aa2c5a1532d689d56
- id: demo-pen-10-free0
  path: free/demo-pen-10-free0.mcap
  label: pen
  instance: pen-10
  kind: free-flight
  split: train
  seed: 2538566092
  params:
    instance_index: 10
    instance_seed: 1754190249
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d129783ccebc1b6b83fbdbca12009b3521fa6f3f183a3f15bdc8fbaea181c62d
- id: demo-pen-10-flown0
  path: flown/demo-pen-10-flown0.mcap
  label: pen
  instance: pen-10
  kind: free-flight
  split: train
  seed: 3589063236
  params:
    instance_index: 10
    instance_seed: 1754190249
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 68f8b921cb57c229963eced6c094891877c531e6c11e1f8bbba8a429c8cc9a17
- id: demo-pen-11-free0
  path: free/demo-pen-11-free0.mcap
  label: pen
  instance: pen-11
  kind: free-flight
  split: train
  seed: 2762291197
  params:
    instance_index: 11
    instance_seed: 3269583209
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 61169544c4a50518949d254aeba19ebff78be6ef732c8fee5a41c842e601f0c0
- id: demo-pen-11-flown0
  path: flown/demo-pen-11-flown0.mcap
  label: pen
  instance: pen-11
  kind: free-flight
  split: train
  seed: 2475419189
  params:
    instance_index: 11
    instance_seed: 3269583209
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1c2414ba9bc65ad695836deb5f0477de1e697012a9124969599eb1352d54d7db
- id: demo-pen-12-free0
  path: free/demo-pen-12-free0.mcap
  label: pen
  instance: pen-12
  kind: free-flight
  split: train
  seed: 2091657400
  params:
    instance_index: 12
    instance_seed: 163117957
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5223b16392636e28891df7551f00560e91cee96e8e7d466d1fe5f924b46222d6
- id: demo-pen-12-flown0
  path: flown/demo-pen-12-flown0.mcap
  label: pen
  instance: pen-12
  kind: free-flight
  split: train
  seed: 1978049581
  params:
    instance_index: 12
    instance_seed: 163117957
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fa67856af5ef8169e23853344a57aa25c09c4f5de465dd866a444d54b073d8bd
- id: demo-pen-13-free0
  path: free/demo-pen-13-free0.mcap
  label: pen
  instance: pen-13
  kind: free-flight
  split: train
  seed: 245811891
  params:
    instance_index: 13
    instance_seed: 1684409658
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ae6bd4226600c129f31ddad042592620d9691c1eeaff0cd98e8f66121d445ff0
- id: demo-pen-13-flown0
  path: flown/demo-pen-13-flown0.mcap
  label: pen
  instance: pen-13
  kind: free-flight
  split: train
  seed: 1390985641
  params:
    instance_index: 13
    instance_seed: 1684409658
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e1e349cced13743eaf13f19b3eafe96cac309d9d4525bdb2564e84d570ffe464
- id: demo-pen-14-free0
  path: free/demo-pen-14-free0.mcap
  label: pen
  instance: pen-14
  kind: free-flight
  split: train
  seed: 4138094288
  params:
    instance_index: 14
    instance_seed: 2911527299
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c5e00c58eb88796a3ff6372f4922da8536767f3f4ce0b639833d27966bb5f12f
- id: demo-pen-14-flown0
  path: flown/demo-pen-14-flown0.mcap
  label: pen
  instance: pen-14
  kind: free-flight
  split: train
  seed: 2093875406
  params:
    instance_index: 14
    instance_seed: 2911527299
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a1485c593ea0b1601eb64176da0544e7bddc061b372f14f8730ce3f652844053
- id: demo-pen-15-free0
  path: free/demo-pen-15-free0.mcap
  label: pen
  instance: pen-15
  kind: free-flight
  split: train
  seed: 3000196643
  params:
    instance_index: 15
    instance_seed: 817502473
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 41930546a55adb2804485fb7dcead38a2b61d8e8d8a4d5b1fc542b3cec773306
- id: demo-pen-15-flown0
  path: flown/demo-pen-15-flown0.mcap
  label: pen
  instance: pen-15
  kind: free-flight
  split: train
  seed: 3890836748
  params:
    instance_index: 15
    instance_seed: 817502473
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ff403753a590fc212ad0933c2e08a983962f857325beb873c50795dfa20114d8
- id: demo-pen-16-free0
  path: free/demo-pen-16-free0.mcap
  label: pen
  instance: pen-16
  kind: free-flight
  split: train
  seed: 2365176982
  params:
    instance_index: 16
    instance_seed: 3207880346
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2719220e51bda6872ac0ea13e7b5a6900307b059697d43ab358a16020c0f6ab5
- id: demo-pen-16-flown0
  path: flown/demo-pen-16-flown0.mcap
  label: pen
  instance: pen-16
  kind: free-flight
  split: train
  seed: 597508790
  params:
    instance_index: 16
    instance_seed: 3207880346
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 26c636767fa559a22aefac4887f715e2e571f7f03d015b242709da226754b8c0
- id: demo-pen-17-free0
  path: free/demo-pen-17-free0.mcap
  label: pen
  instance: pen-17
  kind: free-flight
  split: train
  seed: 1609488870
  params:
    instance_index: 17
    instance_seed: 3077685671
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6a093c30cc5329c586bd23c514f3406260f67986853526622dd0cdedb6333fe5
- id: demo-pen-17-flown0
  path: flown/demo-pen-17-flown0.mcap
  label: pen
  instance: pen-17
  kind: free-flight
  split: train
  seed: 1169819008
  params:
    instance_index: 17
    instance_seed: 3077685671
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b7d4c586282339f88ee336e5796c3339aa85aa3c5e2d7c97b923e1e55f7ac6d4
- id: demo-pen-18-free0
  path: free/demo-pen-18-free0.mcap
  label: pen
  instance: pen-18
  kind: free-flight
  split: train
  seed: 3431847370
  params:
    instance_index: 18
    instance_seed: 566486738
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7947e961f208f84177a3223594f7cbf8973abf9d304cdd56417d87f3ea9ce06c
- id: demo-pen-18-flown0
  path: flown/demo-pen-18-flown0.mcap
  label: pen
  instance: pen-18
  kind: free-flight
  split: train
  seed: 210690360
  params:
    instance_index: 18
    instance_seed: 566486738
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f2d1030c2f13515a6b0d903fe888d4efc6bf1beb5f35a62cdb5a162722102ea8
- id: demo-pen-19-free0
  path: free/demo-pen-19-free0.mcap
  label: pen
  instance: pen-19
  kind: free-flight
  split: train
  seed: 4140666322
  params:
    instance_index: 19
    instance_seed: 2283809948
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0fa90b41c2b5466c33f31fcc352cbebf7684c6ae017d476251fca589c427e728
- id: demo-pen-19-flown0
  path: flown/demo-pen-19-flown0.mcap
  label: pen
  instance: pen-19
  kind: free-flight
  split: train
  seed: 1086909176
  params:
    instance_index: 19
    instance_seed: 2283809948
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 82ea860d66fa41fa5fcdc14429d1a361fd32a94df2c9098c88cbfb8dc1716b90
- id: demo-pen-20-free0
  path: free/demo-pen-20-free0.mcap
  label: pen
  instance: pen-20
  kind: free-flight
  split: train
  seed: 298646932
  params:
    instance_index: 20
    instance_seed: 3756056974
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5226a714d26412949987100fd453dffb38368b4fa4e4cccce2711476b4987d59
- id: demo-pen-20-flown0
  path: flown/demo-pen-20-flown0.mcap
  label: pen
  instance: pen-20
  kind: free-flight
  split: train
  seed: 2135964199
  params:
    instance_index: 20
    instance_seed: 3756056974
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 484219cddba397c46c8056a8cfcbce6b8cbeb1901730c78a0cbb5cb9a02f7abb
- id: demo-pen-21-free0
  path: free/demo-pen-21-free0.mcap
  label: pen
  instance: pen-21
  kind: free-flight
  split: train
  seed: 1916424165
  params:
    instance_index: 21
    instance_seed: 376178749
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1654df331426e2128b83186f8ba708702698f973b61fdb40ae17d059daaeceb2
- id: demo-pen-21-flown0
  path: flown/demo-pen-21-flown0.mcap
  label: pen
  instance: pen-21
  kind: free-flight
  split: train
  seed: 1280210620
  params:
    instance_index: 21
    instance_seed: 376178749
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f5c9ea65c781878f311bdf3d5dcc4ddfb108ad0dba9dd92347fe5040e06f785d
- id: demo-pen-22-free0
  path: free/demo-pen-22-free0.mcap
  label: pen
  instance: pen-22
  kind: free-flight
  split: train
  seed: 3080516164
  params:
    instance_index: 22
    instance_seed: 1755774366
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: aa9c7bdcec081693e9bec736186987ff6227ef00f8548d3d0837eca2049a4944
- id: demo-pen-22-flown0
  path: flown/demo-pen-22-flown0.mcap
  label: pen
  instance: pen-22
  kind: free-flight
  split: train
  seed: 2106858359
  params:
    instance_index: 22
    instance_seed: 1755774366
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 480d27a587302cdc69709c507f9b45f25f971f382d0a2fb68e5683096a1cf22d
- id: demo-pen-23-free0
  path: free/demo-pen-23-free0.mcap
  label: pen
  instance: pen-23
  kind: free-flight
  split: train
  seed: 2682042594
  params:
    instance_index: 23
    instance_seed: 2314966641
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27042c3c56451a6c9f1847bad25978a56c774b3a3f20b89c18e1d7d91c92d480
- id: demo-pen-23-flown0
  path: flown/demo-pen-23-flown0.mcap
  label: pen
  instance: pen-23
  kind: free-flight
  split: train
  seed: 112109825
  params:
    instance_index: 23
    instance_seed: 2314966641
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dbf4d511749813527ca2a5393fb8a7d31ddfcffe7a8018422c5815fd560ecdf5
- id: demo-pen-24-free0
  path: free/demo-pen-24-free0.mcap
  label: pen
  instance: pen-24
  kind: free-flight
  split: train
  seed: 421458370
  params:
    instance_index: 24
    instance_seed: 1209890983
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 87ee86e160855e5b09295b7e4998b5f7dfd82ed4d923e65b74dfb5a24771b749
- id: demo-pen-24-flown0
  path: flown/demo-pen-24-flown0.mcap
  label: pen
  instance: pen-24
  kind: free-flight
  split: train
  seed: 2427405694
  params:
    instance_index: 24
    instance_seed: 1209890983
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 74878f45eb47a1d3a283f370c7b99cdbdf08a5b2c1607928e93adaa22317f238
- id: demo-pen-25-free0
  path: free/demo-pen-25-free0.mcap
  label: pen
  instance: pen-25
  kind: free-flight
  split: train
  seed: 1087812470
  params:
    instance_index: 25
    instance_seed: 263866900
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 54cd33d8e04fc37c38e37584fdc2db3f722aaa31403fcc64a9aadee1d5f88cd6
- id: demo-pen-25-flown0
  path: flown/demo-pen-25-flown0.mcap
  label: pen
  instance: pen-25
  kind: free-flight
  split: train
  seed: 2441292307
  params:
    instance_index: 25
    instance_seed: 263866900
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1146cf1e3dade64d2b2e2ed17d99f784da16cc05cae46490ca71d5ab191f860a
- id: demo-pen-26-free0
  path: free/demo-pen-26-free0.mcap
  label: pen
  instance: pen-26
  kind: free-flight
  split: train
  seed: 4197413511
  params:
    instance_index: 26
    instance_seed: 4043028467
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 515e20178deee59228f91efdf0a616b9a7cb06f885c1244c2d61de8b588efdfe
- id: demo-pen-26-flown0
  path: flown/demo-pen-26-flown0.mcap
  label: pen
  instance: pen-26
  kind: free-flight
  split: train
  seed: 2083799918
  params:
    instance_index: 26
    instance_seed: 4043028467
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3478f0365208503c62637951a8d9371295ad9a77c588c4ac957820d214e2c4d1
- id: demo-pen-27-free0
  path: free/demo-pen-27-free0.mcap
  label: pen
  instance: pen-27
  kind: free-flight
  split: train
  seed: 3876787584
  params:
    instance_index: 27
    instance_seed: 2698049476
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ddaca570200d2f528cf2926e1275d02a73d932309c0e566c661bc3fb7619306a
- id: demo-pen-27-flown0
  path: flown/demo-pen-27-flown0.mcap
  label: pen
  instance: pen-27
  kind: free-flight
  split: train
  seed: 1619150491
  params:
    instance_index: 27
    instance_seed: 2698049476
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 63bf46b8822bec18369b96c0fb73e0190a9419282c1e1d2928ea600c2c6aacc6
- id: demo-pen-28-free0
  path: free/demo-pen-28-free0.mcap
  label: pen
  instance: pen-28
  kind: free-flight
  split: train
  seed: 58719295
  params:
    instance_index: 28
    instance_seed: 2078643825
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f4860ff15fbebd909ae6d9ec636540665f54a0aebd353e579fb03508144f1d9e
- id: demo-pen-28-flown0
  path: flown/demo-pen-28-flown0.mcap
  label: pen
  instance: pen-28
  kind: free-flight
  split: train
  seed: 1697681620
  params:
    instance_index: 28
    instance_seed: 2078643825
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6be52ff33f615300192b8d80ffa746f0aeb8d0943bebc7df4d6ff876a4e5ad7c
- id: demo-pen-29-free0
  path: free/demo-pen-29-free0.mcap
  label: pen
  instance: pen-29
  kind: free-flight
  split: train
  seed: 482364088
  params:
    instance_index: 29
    instance_seed: 2030781380
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c9772cd90de38d2292613faff489ba8d430344eabf9588aef2e0acb2528bde6d
- id: demo-pen-29-flown0
  path: flown/demo-pen-29-flown0.mcap
  label: pen
  instance: pen-29
  kind: free-flight
  split: train
  seed: 2470349965
  params:
    instance_index: 29
    instance_seed: 2030781380
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0349bde95ac4d2c18dbfc8394fabc6e4aa520498314177445e972b108222e0d0
- id: demo-pen-30-free0
  path: free/demo-pen-30-free0.mcap
  label: pen
  instance: pen-30
  kind: free-flight
  split: train
  seed: 2614614925
  params:
    instance_index: 30
    instance_seed: 689812448
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fdfbfc1b5a1f2f8ca139785fcce00a3a2dba71e6093af7f3fd00f3ce1be04127
- id: demo-pen-30-flown0
  path: flown/demo-pen-30-flown0.mcap
  label: pen
  instance: pen-30
  kind: free-flight
  split: train
  seed: 783935199
  params:
    instance_index: 30
    instance_seed: 689812448
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 77aad16b9a5c52fb1b7bc326290b69d5eea8cb6aad439f06c5f200cfdd1efd20
- id: demo-pen-31-free0
  path: free/demo-pen-31-free0.mcap
  label: pen
  instance: pen-31
  kind: free-flight
  split: train
  seed: 717258644
  params:
    instance_index: 31
    instance_seed: 1393286092
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 857b4edc3dd79f2b8465e14d193a1c3b2a3c24b459e9b40c7bedbfe379502730
- id: demo-pen-31-flown0
  path: flown/demo-pen-31-flown0.mcap
  label: pen
  instance: pen-31
  kind: free-flight
  split: train
  seed: 3346528832
  params:
    instance_index: 31
    instance_seed: 1393286092
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 65b1c2200ac1bdc682d5dfa47a88ae0613123c8c33dbee24fc3318c7f393761d
- id: demo-pen-32-free0
  path: free/demo-pen-32-free0.mcap
  label: pen
  instance: pen-32
  kind: free-flight
  split: train
  seed: 2530868712
  params:
    instance_index: 32
    instance_seed: 2513267463
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0b0c7ede9ab2de9cd8c2f7142cbccccfd8f49afed5fa5430b38215bd855f28c3
- id: demo-pen-32-flown0
  path: flown/demo-pen-32-flown0.mcap
  label: pen
  instance: pen-32
  kind: free-flight
  split: train
  seed: 1952833434
  params:
    instance_index: 32
    instance_seed: 2513267463
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9ee8ed5052e2d0744e5e25c50b19f81eceeed0292de977ad9cb9b6416b48e4be
- id: demo-pen-33-free0
  path: free/demo-pen-33-free0.mcap
  label: pen
  instance: pen-33
  kind: free-flight
  split: train
  seed: 1428202872
  params:
    instance_index: 33
    instance_seed: 619817410
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cab37fcb23766aa4b4a4d105d9ff43c160e1c1dce50395a79a361057c1bcafc4
- id: demo-pen-33-flown0
  path: flown/demo-pen-33-flown0.mcap
  label: pen
  instance: pen-33
  kind: free-flight
  split: train
  seed: 1347379467
  params:
    instance_index: 33
    instance_seed: 619817410
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fe65bafecc6f8b46142aa1e7177c8821a6861a37ae0ba11ac5d140d8e85d6c46
- id: demo-pen-34-free0
  path: free/demo-pen-34-free0.mcap
  label: pen
  instance: pen-34
  kind: free-flight
  split: train
  seed: 1869818118
  params:
    instance_index: 34
    instance_seed: 2009349732
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a19ff90bf6cddacd4e6475745ab98a5a1d297c8ea6ed9ff7eacf1d1d83fd4d5a
- id: demo-pen-34-flown0
  path: flown/demo-pen-34-flown0.mcap
  label: pen
  instance: pen-34
  kind: free-flight
  split: train
  seed: 4102567459
  params:
    instance_index: 34
    instance_seed: 2009349732
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4329745f026af19b67cf1cea6c51804bc3ac3e5c75198282723851c4103e0755
- id: demo-pen-35-free0
  path: free/demo-pen-35-free0.mcap
  label: pen
  instance: pen-35
  kind: free-flight
  split: train
  seed: 2278143067
  params:
    instance_index: 35
    instance_seed: 2745735902
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5890e4efda8128179e42d87a59bdb1e2ba1adb29071abfa1c68c4be4a7681112
- id: demo-pen-35-flown0
  path: flown/demo-pen-35-flown0.mcap
  label: pen
  instance: pen-35
  kind: free-flight
  split: train
  seed: 813955258
  params:
    instance_index: 35
    instance_seed: 2745735902
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7bdae216cd52b9047e774fa2ef0eeea44736628d8269db098e17674975433aa6
- id: demo-pen-36-free0
  path: free/demo-pen-36-free0.mcap
  label: pen
  instance: pen-36
  kind: free-flight
  split: train
  seed: 1549251773
  params:
    instance_index: 36
    instance_seed: 611687004
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 774aaf41ecefebf14434f578a9838c831a1501e2ce1ea91888a8a5ac11a0e33c
- id: demo-pen-36-flown0
  path: flown/demo-pen-36-flown0.mcap
  label: pen
  instance: pen-36
  kind: free-flight
  split: train
  seed: 3460413723
  params:
    instance_index: 36
    instance_seed: 611687004
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cbaf9f8983e820617686e580c56041d1ba109dbda275f1c8e05f2a20d82d5976
- id: demo-pen-37-free0
  path: free/demo-pen-37-free0.mcap
  label: pen
  instance: pen-37
  kind: free-flight
  split: train
  seed: 1677940320
  params:
    instance_index: 37
    instance_seed: 1665608410
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3c74a8f12328695f696d048829242067efb5172784dc9404e39898c76beac92f
- id: demo-pen-37-flown0
  path: flown/demo-pen-37-flown0.mcap
  label: pen
  instance: pen-37
  kind: free-flight
  split: train
  seed: 904207699
  params:
    instance_index: 37
    instance_seed: 1665608410
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b82d735df1be717656457614b3631644990121889d61d8f3e617dfa7a5a1afc5
- id: demo-pen-38-free0
  path: free/demo-pen-38-free0.mcap
  label: pen
  instance: pen-38
  kind: free-flight
  split: train
  seed: 1294603188
  params:
    instance_index: 38
    instance_seed: 3265102991
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9c0bd63cfa914d19d0824fb2dbd37a4a022456e093cbd893a8fd46a9b89404e1
- id: demo-pen-38-flown0
  path: flown/demo-pen-38-flown0.mcap
  label: pen
  instance: pen-38
  kind: free-flight
  split: train
  seed: 1757013662
  params:
    instance_index: 38
    instance_seed: 3265102991
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d80d70d88521687f80a8fe8cf658d11ab3e4d187691d763f06ec4bfaf88c9313
- id: demo-pen-39-free0
  path: free/demo-pen-39-free0.mcap
  label: pen
  instance: pen-39
  kind: free-flight
  split: train
  seed: 1976648809
  params:
    instance_index: 39
    instance_seed: 1338620693
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c4a4de6dfebcd2de850d7c0141624951ee719c42334618eae49a602dbb36cec8
- id: demo-pen-39-flown0
  path: flown/demo-pen-39-flown0.mcap
  label: pen
  instance: pen-39
  kind: free-flight
  split: train
  seed: 1290796594
  params:
    instance_index: 39
    instance_seed: 1338620693
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ba7319d3ae31cd5ced2e2bb7c613dffcb8affc1db674eb40543a9556f012f3ec
- id: demo-pen-40-free0
  path: free/demo-pen-40-free0.mcap
  label: pen
  instance: pen-40
  kind: free-flight
  split: val
  seed: 2132504722
  params:
    instance_index: 40
    instance_seed: 2321943934
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 52d905dffa2665eb6caffcc6b1e0c49edf1ba1cdbdc1a244ee6b44865dac9886
- id: demo-pen-41-free0
  path: free/demo-pen-41-free0.mcap
  label: pen
  instance: pen-41
  kind: free-flight
  split: val
  seed: 2694791378
  params:
    instance_index: 41
    instance_seed: 101595736
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8ad227ec0d7b1c3ab67e1ad9eea922f2dc6e68282190edd7f5d8201f1fc4c70a
- id: demo-pen-42-free0
  path: free/demo-pen-42-free0.mcap
  label: pen
  instance: pen-42
  kind: free-flight
  split: val
  seed: 3981975370
  params:
    instance_index: 42
    instance_seed: 269190533
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 20082e7340912ea1dae60312d56b81cd2e5abb002e75746e2f49e95d773c590f
- id: demo-pen-43-free0
  path: free/demo-pen-43-free0.mcap
  label: pen
  instance: pen-43
  kind: free-flight
  split: test
  seed: 1240703245
  params:
    instance_index: 43
    instance_seed: 2167457239
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d3c845de7d4fcb615c4d83437c7148780c45d17dfa3263317d69210ce9984ef7
- id: demo-pen-44-free0
  path: free/demo-pen-44-free0.mcap
  label: pen
  instance: pen-44
  kind: free-flight
  split: test
  seed: 2966573603
  params:
    instance_index: 44
    instance_seed: 2654585977
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 519b81b01ae8ab29b01514fe9dcddacbda051a4a829f5205bdab0dfe469ccbf5
- id: demo-pen-45-free0
  path: free/demo-pen-45-free0.mcap
  label: pen
  instance: pen-45
  kind: free-flight
  split: test
  seed: 1652123149
  params:
    instance_index: 45
    instance_seed: 2530600402
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e93bfd8bc55848d8b180d205f95708e61680c35143002a4516b9bd1d60d1d3ae
- id: demo-pen-46-free0
  path: free/demo-pen-46-free0.mcap
  label: pen
  instance: pen-46
  kind: free-flight
  split: test
  seed: 470503970
  params:
    instance_index: 46
    instance_seed: 2858552126
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f5bb717052538c464f5a9305cdcce598f3eb5b41e6209511db0e6ecb1b6b4c7c
- id: demo-pen-47-free0
  path: free/demo-pen-47-free0.mcap
  label: pen
  instance: pen-47
  kind: free-flight
  split: test
  seed: 3933433198
  params:
    instance_index: 47
    instance_seed: 1730337255
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 60e14d45c164d673adc4b2d9e8392d9195b839acdc3b495b278d7bf03e519989
- id: demo-box-00-free0
  path: free/demo-box-00-free0.mcap
  label: box
  instance: box-00
  kind: free-flight
  split: train
  seed: 2361480966
  params:
    instance_index: 0
    instance_seed: 3964924996
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ded83141e39ba9aab3008421e069a3cdaf4b3c5f0507996f711eec22b6bc6564
- id: demo-box-00-flown0
  path: flown/demo-box-00-flown0.mcap
  label: box
  instance: box-00
  kind: free-flight
  split: train
  seed: 622747047
  params:
    instance_index: 0
    instance_seed: 3964924996
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f96c94f1ba595667e2e5c04ecb4f97e0330320360e36010d1b0761135f31845a
- id: demo-box-01-free0
  path: free/demo-box-01-free0.mcap
  label: box
  instance: box-01
  kind: free-flight
  split: train
  seed: 2372972340
  params:
    instance_index: 1
    instance_seed: 901243215
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 16392eb9b19033d951954e7b7e1a93d221fc21f6c3760441830429c726287229
- id: demo-box-01-flown0
  path: flown/demo-box-01-flown0.mcap
  label: box
  instance: box-01
  kind: free-flight
  split: train
  seed: 1225487317
  params:
    instance_index: 1
    instance_seed: 901243215
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e728565be6c67c8defa3a16bb7c8e4dd02c56312ffd8bf852272f843efdb5f10
- id: demo-box-02-free0
  path: free/demo-box-02-free0.mcap
  label: box
  instance: box-02
  kind: free-flight
  split: train
  seed: 2868988164
  params:
    instance_index: 2
    instance_seed: 3884055042
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9920a6856eea6cc3535fe3b674fe14ce9463f8a9cdaa2b0a214bc3ca8753ecf6
- id: demo-box-02-flown0
  path: flown/demo-box-02-flown0.mcap
  label: box
  instance: box-02
  kind: free-flight
  split: train
  seed: 973577569
  params:
    instance_index: 2
    instance_seed: 3884055042
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7b8d46bd449be6d52b222a348566992414e64b1ae046aa43bbed74102930973f
- id: demo-box-03-free0
  path: free/demo-box-03-free0.mcap
  label: box
  instance: box-03
  kind: free-flight
  split: train
  seed: 1226300666
  params:
    instance_index: 3
    instance_seed: 1680122868
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c19826db7d5d2ba9fa40122b7ee356c30d0894b6370e73381c7c713511274333
- id: demo-box-03-flown0
  path: flown/demo-box-03-flown0.mcap
  label: box
  instance: box-03
  kind: free-flight
  split: train
  seed: 3273647931
  params:
    instance_index: 3
    instance_seed: 1680122868
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cd23a43c3d7f5aea9ed321f29a5c9261e484857c4d451c440465daf5cafe6837
- id: demo-box-04-free0
  path: free/demo-box-04-free0.mcap
  label: box
  instance: box-04
  kind: free-flight
  split: train
  seed: 2140201189
  params:
    instance_index: 4
    instance_seed: 1735430462
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 224fce6badc828d0b158a8e08d2e9cf2a0a609be5ca115f875e669bd53c2f026
- id: demo-box-04-flown0
  path: flown/demo-box-04-flown0.mcap
  label: box
  instance: box-04
  kind: free-flight
  split: train
  seed: 2272389664
  params:
    instance_index: 4
    instance_seed: 1735430462
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cb7a4feca52d6a0e50c73f305f75cafe051a02b209a54c77b9ba7f727c2fb772
- id: demo-box-05-free0
  path: free/demo-box-05-free0.mcap
  label: box
  instance: box-05
  kind: free-flight
  split: train
  seed: 3461287106
  params:
    instance_index: 5
    instance_seed: 3507651262
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 94d03a3abfe453128b6947ad8b6e0afb63cd24cda30418bde2b364b84dd74ab3
- id: demo-box-05-flown0
  path: flown/demo-box-05-flown0.mcap
  label: box
  instance: box-05
  kind: free-flight
  split: train
  seed: 3459600808
  params:
    instance_index: 5
    instance_seed: 3507651262
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7cb74e69d0d1f5dcbd11dc11ac7c6d0b82b4cb432b7b1007f389fdbd6bde13ed
- id: demo-box-06-free0
  path: free/demo-box-06-free0.mcap
  label: box
  instance: box-06
  kind: free-flight
  split: train
  seed: 3715863587
  params:
    instance_index: 6
    instance_seed: 2628780106
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6bbdf92c90c285ced1c5d4f3e78f95db05f77eb6aff52dd6f61409597414ab55
- id: demo-box-06-flown0
  path: flown/demo-box-06-flown0.mcap
  label: box
  instance: box-06
  kind: free-flight
  split: train
  seed: 1764700844
  params:
    instance_index: 6
    instance_seed: 2628780106
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 31c8fa4f71c920ba810efda47ea79ab71b0d83a500f4d07b43e4411b443482eb
- id: demo-box-07-free0
  path: free/demo-box-07-free0.mcap
  label: box
  instance: box-07
  kind: free-flight
  split: train
  seed: 3231487652
  params:
    instance_index: 7
    instance_seed: 253989330
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7102b155b5395e92480fc8ef6312a1ca4871efeccd92b59089a6897b00006ce3
- id: demo-box-07-flown0
  path: flown/demo-box-07-flown0.mcap
  label: box
  instance: box-07
  kind: free-flight
  split: train
  seed: 2418985984
  params:
    instance_index: 7
    instance_seed: 253989330
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 93326205a74739947327c75999de3f3baf32ccb74cfd4d8bd29b919c01be1251
- id: demo-box-08-free0
  path: free/demo-box-08-free0.mcap
  label: box
  instance: box-08
  kind: free-flight
  split: train
  seed: 2575986351
  params:
    instance_index: 8
    instance_seed: 1236819798
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7f315e9e9b620abc0939cb534349a2cfe62c17578a5fa4f40b39b95af2c0d26b
- id: demo-box-08-flown0
  path: flown/demo-box-08-flown0.mcap
  label: box
  instance: box-08
  kind: free-flight
  split: train
  seed: 334618922
  params:
    instance_index: 8
    instance_seed: 1236819798
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 57d505a01dbd74976c9a688d18aaad8767f6d0dfa4547c0f9719ef86b9a76061
- id: demo-box-09-free0
  path: free/demo-box-09-free0.mcap
  label: box
  instance: box-09
  kind: free-flight
  split: train
  seed: 2333256806
  params:
    instance_index: 9
    instance_seed: 4206527951
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7cc7640a08c50d921293699a3e811229ad461d92d4220e4343c70d595c61d315
- id: demo-box-09-flown0
  path: flown/demo-box-09-flown0.mcap
  label: box
  instance: box-09
  kind: free-flight
  split: train
  seed: 1699335305
  params:
    instance_index: 9
    instance_seed: 4206527951
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 94713c2296a723cd777be1252459b570793abdd1e1e2cb5230c31e6e5eb643b0
- id: demo-box-10-free0
  path: free/demo-box-10-free0.mcap
  label: box
  instance: box-10
  kind: free-flight
  split: train
  seed: 2361788933
  params:
    instance_index: 10
    instance_seed: 3374987636
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6d37369d9aed6f3060700e709a2978181404b7e540ea6bbb22a2247e67a553da
- id: demo-box-10-flown0
  path: flown/demo-box-10-flown0.mcap
  label: box
  instance: box-10
  kind: free-flight
  split: train
  seed: 641311667
  params:
    instance_index: 10
    instance_seed: 3374987636
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 77e6e5ad804eb59ce2670d436966190d9a2bff38f057d02692528a4a93e097dc
- id: demo-box-11-free0
  path: free/demo-box-11-free0.mcap
  label: box
  instance: box-11
  kind: free-flight
  split: train
  seed: 350686885
  params:
    instance_index: 11
    instance_seed: 3121772807
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2a058b49bef3dec6f44feefa8b5f7b69effaf3db3750e71f59494d84caff196b
- id: demo-box-11-flown0
  path: flown/demo-box-11-flown0.mcap
  label: box
  instance: box-11
  kind: free-flight
  split: train
  seed: 1975343082
  params:
    instance_index: 11
    instance_seed: 3121772807
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 98bf44551d05b3a13bedd1936645378b8b8c38a65da2e3219e9e21f5b9a04e4e
- id: demo-box-12-free0
  path: free/demo-box-12-free0.mcap
  label: box
  instance: box-12
  kind: free-flight
  split: train
  seed: 394497299
  params:
    instance_index: 12
    instance_seed: 2774424488
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 00f32e64340ab88867d57616d8f74f9489d39e3d358e1a198979df804de17eb7
- id: demo-box-12-flown0
  path: flown/demo-box-12-flown0.mcap
  label: box
  instance: box-12
  kind: free-flight
  split: train
  seed: 2898552524
  params:
    instance_index: 12
    instance_seed: 2774424488
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7a382ffd45c25b44f212125ba050948f87ebf012f131d0322f33b3c78f8423f4
- id: demo-box-13-free0
  path: free/demo-box-13-free0.mcap
  label: box
  instance: box-13
  kind: free-flight
  split: train
  seed: 2090726379
  params:
    instance_index: 13
    instance_seed: 2525707706
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 30562c4d4ad469ab17097a88319b48ab84bf9dcc545371e70faa93dfb8d8ed69
- id: demo-box-13-flown0
  path: flown/demo-box-13-flown0.mcap
  label: box
  instance: box-13
  kind: free-flight
  split: train
  seed: 930163096
  params:
    instance_index: 13
    instance_seed: 2525707706
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8ca8b7d0dba3df6b0739e429addf7d3898b71f6348ee5a2d9d7b418b9b296e46
- id: demo-box-14-free0
  path: free/demo-box-14-free0.mcap
  label: box
  instance: box-14
  kind: free-flight
  split: train
  seed: 3635248793
  params:
    instance_index: 14
    instance_seed: 3019817973
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c37352c02dbffd8d0271452dae7955bd0f96f14f1252425b1fd94b0678a31d2b
- id: demo-box-14-flown0
  path: flown/demo-box-14-flown0.mcap
  label: box
  instance: box-14
  kind: free-flight
  split: train
  seed: 2890627061
  params:
    instance_index: 14
    instance_seed: 3019817973
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b6b3cbb908df1394a319f3310a7054c28050b22ab8d0e205a561030829d81581
- id: demo-box-15-free0
  path: free/demo-box-15-free0.mcap
  label: box
  instance: box-15
  kind: free-flight
  split: train
  seed: 1325164169
  params:
    instance_index: 15
    instance_seed: 883346416
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 31cdf7e7862d63b5daa50a44941c5662587c4fcf2832d75d06a99f8b3b79ed0a
- id: demo-box-15-flown0
  path: flown/demo-box-15-flown0.mcap
  label: box
  instance: box-15
  kind: free-flight
  split: train
  seed: 1316519949
  params:
    instance_index: 15
    instance_seed: 883346416
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6471c5a63d875bb24bd33e1fdb0168b9e064e651e8ab69e4a44896a832b89dd0
- id: demo-box-16-free0
  path: free/demo-box-16-free0.mcap
  label: box
  instance: box-16
  kind: free-flight
  split: train
  seed: 1121097137
  params:
    instance_index: 16
    instance_seed: 3142248894
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e1d4a6ade7ee36349c2b29c4dd622fb5d486c1dfc4dc296d37d0d3a22b7eade7
- id: demo-box-16-flown0
  path: flown/demo-box-16-flown0.mcap
  label: box
  instance: box-16
  kind: free-flight
  split: train
  seed: 1795031744
  params:
    instance_index: 16
    instance_seed: 3142248894
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bc9c3cc853c6ad227d4b927f0c5666adcb48866d917c4a49d51187b4d0ce7be7
- id: demo-box-17-free0
  path: free/demo-box-17-free0.mcap
  label: box
  instance: box-17
  kind: free-flight
  split: train
  seed: 4283553912
  params:
    instance_index: 17
    instance_seed: 4138840400
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fd8d2042458e644f65211b0643206f6b243ea31bbfaf5f6deaef4fef8a4e8c72
- id: demo-box-17-flown0
  path: flown/demo-box-17-flown0.mcap
  label: box
  instance: box-17
  kind: free-flight
  split: train
  seed: 4007776626
  params:
    instance_index: 17
    instance_seed: 4138840400
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8a930df6af4ec7da5af13acdc8e5d435aee72eb5f4f78527a39cf2dc99898990
- id: demo-box-18-free0
  path: free/demo-box-18-free0.mcap
  label: box
  instance: box-18
  kind: free-flight
  split: train
  seed: 426628604
  params:
    instance_index: 18
    instance_seed: 2965153134
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3f622370b99e90b1ffcd9226f95c42b52b08df91aed522f5af8757f32bfc6d3b
- id: demo-box-18-flown0
  path: flown/demo-box-18-flown0.mcap
  label: box
  instance: box-18
  kind: free-flight
  split: train
  seed: 450892141
  params:
    instance_index: 18
    instance_seed: 2965153134
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ed4335c0daf1c24f39193d15df2bf1758d1ba5ff12a51de2b66d621462de3dbc
- id: demo-box-19-free0
  path: free/demo-box-19-free0.mcap
  label: box
  instance: box-19
  kind: free-flight
  split: train
  seed: 2308360014
  params:
    instance_index: 19
    instance_seed: 3144531634
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e498554556bd05740c68481832c80445e1b7f35e87754763d49af92eeedc3716
- id: demo-box-19-flown0
  path: flown/demo-box-19-flown0.mcap
  label: box
  instance: box-19
  kind: free-flight
  split: train
  seed: 1019969909
  params:
    instance_index: 19
    instance_seed: 3144531634
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e87125b2cfc51a925b71b66d29c5b5ed0a4da0dddcf5547f528b6db74cd197c4
- id: demo-box-20-free0
  path: free/demo-box-20-free0.mcap
  label: box
  instance: box-20
  kind: free-flight
  split: train
  seed: 2874071918
  params:
    instance_index: 20
    instance_seed: 123767164
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c21f223fb00193e54ba227ebbdbeee87a7c43b2c892c1fea00cb22d681422781
- id: demo-box-20-flown0
  path: flown/demo-box-20-flown0.mcap
  label: box
  instance: box-20
  kind: free-flight
  split: train
  seed: 753864154
  params:
    instance_index: 20
    instance_seed: 123767164
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 84fed836dd4ce60fc3f6aa40c49def5176382955ae0a4fc5d35c73fc79cb8200
- id: demo-box-21-free0
  path: free/demo-box-21-free0.mcap
  label: box
  instance: box-21
  kind: free-flight
  split: train
  seed: 2772545443
  params:
    instance_index: 21
    instance_seed: 3103184617
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 17ef0df72d70dabead18addbea4b03ad40b8d10081923e8c2d4aa7ee88a21871
- id: demo-box-21-flown0
  path: flown/demo-box-21-flown0.mcap
  label: box
  instance: box-21
  kind: free-flight
  split: train
  seed: 2068003176
  params:
    instance_index: 21
    instance_seed: 3103184617
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4e2be5a26f06cecfd975c87582c0cdd24c19dc7514baf710a8ebdaa5736208df
- id: demo-box-22-free0
  path: free/demo-box-22-free0.mcap
  label: box
  instance: box-22
  kind: free-flight
  split: train
  seed: 184572915
  params:
    instance_index: 22
    instance_seed: 863308391
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dadc25a871b7113075a3e762e74a5b1ae6c03d0f80506f6aa921f7ccb29d01af
- id: demo-box-22-flown0
  path: flown/demo-box-22-flown0.mcap
  label: box
  instance: box-22
  kind: free-flight
  split: train
  seed: 211024043
  params:
    instance_index: 22
    instance_seed: 863308391
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 17171538b4d61945824e048776aaafaf667032485ee17f7ec8440a47474e97db
- id: demo-box-23-free0
  path: free/demo-box-23-free0.mcap
  label: box
  instance: box-23
  kind: free-flight
  split: train
  seed: 4000247397
  params:
    instance_index: 23
    instance_seed: 1836552065
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f0529e79018d13b6dc16a7dec4ca44b51d429d10f46b2680d730a5dd3a669263
- id: demo-box-23-flown0
  path: flown/demo-box-23-flown0.mcap
  label: box
  instance: box-23
  kind: free-flight
  split: train
  seed: 13198863
  params:
    instance_index: 23
    instance_seed: 1836552065
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0e7d48f898d62277b299fb5188db12a8a5e20f0f8e025170537a1eb950a63d81
- id: demo-box-24-free0
  path: free/demo-box-24-free0.mcap
  label: box
  instance: box-24
  kind: free-flight
  split: train
  seed: 2845559898
  params:
    instance_index: 24
    instance_seed: 970837444
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b87b376fd30e4d075548ebadc194aef2f4cdf2cc30aa94936443e2087bafa53f
- id: demo-box-24-flown0
  path: flown/demo-box-24-flown0.mcap
  label: box
  instance: box-24
  kind: free-flight
  split: train
  seed: 2593220334
  params:
    instance_index: 24
    instance_seed: 970837444
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d9a80be892d6b257c0d2c7e655f1d24e833e439f6d607a04462688a0010fb79d
- id: demo-box-25-free0
  path: free/demo-box-25-free0.mcap
  label: box
  instance: box-25
  kind: free-flight
  split: train
  seed: 3659975196
  params:
    instance_index: 25
    instance_seed: 1650982897
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5cb77abc2d9442082df4ae5433ef8e726116b1478004caa8d37f01a702ff278d
- id: demo-box-25-flown0
  path: flown/demo-box-25-flown0.mcap
  label: box
  instance: box-25
  kind: free-flight
  split: train
  seed: 1188713139
  params:
    instance_index: 25
    instance_seed: 1650982897
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d31d9e25e0845fb933bf97b2924d521ede135f256bc0d83ebf0917245d459645
- id: demo-box-26-free0
  path: free/demo-box-26-free0.mcap
  label: box
  instance: box-26
  kind: free-flight
  split: train
  seed: 170498180
  params:
    instance_index: 26
    instance_seed: 3325602063
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 65d46eca7a57155c112fea89700868d1d27730ecbcafa3ea674274e8817a30df
- id: demo-box-26-flown0
  path: flown/demo-box-26-flown0.mcap
  label: box
  instance: box-26
  kind: free-flight
  split: train
  seed: 3981920005
  params:
    instance_index: 26
    instance_seed: 3325602063
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b8703e82f6622bdb35d7766b502f30691c65684c9ba6548755d8d79f33f3e1fb
- id: demo-box-27-free0
  path: free/demo-box-27-free0.mcap
  label: box
  instance: box-27
  kind: free-flight
  split: train
  seed: 2184050508
  params:
    instance_index: 27
    instance_seed: 1953701558
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b0738f9020ab7003d7ff74d72cd63f63b51e715bf6b239749b2abf311c3f8151
- id: demo-box-27-flown0
  path: flown/demo-box-27-flown0.mcap
  label: box
  instance: box-27
  kind: free-flight
  split: train
  seed: 4044769743
  params:
    instance_index: 27
    instance_seed: 1953701558
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c59a890f7c57a16d946972c117511386e2af671ae83e4e19989ec0c397ab5dab
- id: demo-box-28-free0
  path: free/demo-box-28-free0.mcap
  label: box
  instance: box-28
  kind: free-flight
  split: train
  seed: 1898716874
  params:
    instance_index: 28
    instance_seed: 1324946030
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e26ef0a4d604e9996ff011a45adee83d29decc574f6b270a47efa8621109157b
- id: demo-box-28-flown0
  path: flown/demo-box-28-flown0.mcap
  label: box
  instance: box-28
  kind: free-flight
  split: train
  seed: 984186236
  params:
    instance_index: 28
    instance_seed: 1324946030
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2cb28ea3bc955c836b5323d77ac7029c3be52381f4a2647c0ef0f48bdbe124bf
- id: demo-box-29-free0
  path: free/demo-box-29-free0.mcap
  label: box
  instance: box-29
  kind: free-flight
  split: train
  seed: 375677737
  params:
    instance_index: 29
    instance_seed: 3694125554
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9ee5b243f54a0ccd5c70b48ee2b854846ecbbcca049a2ee2297bdfb0ccd0a212
- id: demo-box-29-flown0
  path: flown/demo-box-29-flown0.mcap
  label: box
  instance: box-29
  kind: free-flight
  split: train
  seed: 1945140014
  params:
    instance_index: 29
    instance_seed: 3694125554
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 136d8a666ff5717ba011c30c458e24522ef56d3c024ad327f8116f3288f67d7b
- id: demo-box-30-free0
  path: free/demo-box-30-free0.mcap
  label: box
  instance: box-30
  kind: free-flight
  split: train
  seed: 2717826487
  params:
    instance_index: 30
    instance_seed: 3341987026
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 325f6a3c1d179e09ad3c60bf2155343742500548cb894a3acbc8ab12df1feba0
- id: demo-box-30-flown0
  path: flown/demo-box-30-flown0.mcap
  label: box
  instance: box-30
  kind: free-flight
  split: train
  seed: 1997704098
  params:
    instance_index: 30
    instance_seed: 3341987026
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 70e6aa42231531671ae4894f274147cdee3b0d815b27da78d66503c1fdef0633
- id: demo-box-31-free0
  path: free/demo-box-31-free0.mcap
  label: box
  instance: box-31
  kind: free-flight
  split: train
  seed: 3786442209
  params:
    instance_index: 31
    instance_seed: 619337180
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 92aa1c14874a0c218a4a85f6a2485b7da9708573a85803b8ea651491711c26a8
- id: demo-box-31-flown0
  path: flown/demo-box-31-flown0.mcap
  label: box
  instance: box-31
  kind: free-flight
  split: train
  seed: 2108744699
  params:
    instance_index: 31
    instance_seed: 619337180
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3409847d64cc5a709a72ced9598f7c85c55ab65703014df862bf75a84324d7e8
- id: demo-box-32-free0
  path: free/demo-box-32-free0.mcap
  label: box
  instance: box-32
  kind: free-flight
  split: train
  seed: 4142261906
  params:
    instance_index: 32
    instance_seed: 3688901223
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fb62cd6d4ca9ae0e80fa95f22828605c158cdde7ba06ffe695a110bda2e3e0e7
- id: demo-box-32-flown0
  path: flown/demo-box-32-flown0.mcap
  label: box
  instance: box-32
  kind: free-flight
  split: train
  seed: 1769859746
  params:
    instance_index: 32
    instance_seed: 3688901223
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a2d8fed002c0ad8ae5e7a0c73fcd9fc3fcd7675beef52645ab77d2b044ac5d5c
- id: demo-box-33-free0
  path: free/demo-box-33-free0.mcap
  label: box
  instance: box-33
  kind: free-flight
  split: train
  seed: 2032108933
  params:
    instance_index: 33
    instance_seed: 3379756729
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6d901fde856d2670886a9e838c0e0357d9183b28f883dbfa68fa1c7654ebb867
- id: demo-box-33-flown0
  path: flown/demo-box-33-flown0.mcap
  label: box
  instance: box-33
  kind: free-flight
  split: train
  seed: 2995753478
  params:
    instance_index: 33
    instance_seed: 3379756729
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 25dee6df02e87be24cb0754fbfc6e332c58e039d16f56a91d9bbbac1a05fa801
- id: demo-box-34-free0
  path: free/demo-box-34-free0.mcap
  label: box
  instance: box-34
  kind: free-flight
  split: train
  seed: 2027169494
  params:
    instance_index: 34
    instance_seed: 2545558809
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 899a9d33902a9442fe0ddeba747bd77acd997e500f819f19ae2961458ba3f8b0
- id: demo-box-34-flown0
  path: flown/demo-box-34-flown0.mcap
  label: box
  instance: box-34
  kind: free-flight
  split: train
  seed: 95723896
  params:
    instance_index: 34
    instance_seed: 2545558809
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bbb9b2eb3fb957cf9ae7420368f23a002767ff42956cd818f14ced70a3971a5d
- id: demo-box-35-free0
  path: free/demo-box-35-free0.mcap
  label: box
  instance: box-35
  kind: free-flight
  split: train
  seed: 356253065
  params:
    instance_index: 35
    instance_seed: 2802296688
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3b6a10d9312ba8ed4b8dbe678cb0d7e562c53997bc0222234c7fc9684bd2edec
- id: demo-box-35-flown0
  path: flown/demo-box-35-flown0.mcap
  label: box
  instance: box-35
  kind: free-flight
  split: train
  seed: 584093726
  params:
    instance_index: 35
    instance_seed: 2802296688
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 96ddcc0cdb17286558316a2b55ee1c31d7a581a444f85e47d53562ef9e9783f8
- id: demo-box-36-free0
  path: free/demo-box-36-free0.mcap
  label: box
  instance: box-36
  kind: free-flight
  split: train
  seed: 3079391627
  params:
    instance_index: 36
    instance_seed: 2028628464
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 883f405374b755d67bed41a7eb4f53b7e9633c49706bb576ff7f90c3603f5dde
- id: demo-box-36-flown0
  path: flown/demo-box-36-flown0.mcap
  label: box
  instance: box-36
  kind: free-flight
  split: train
  seed: 528357213
  params:
    instance_index: 36
    instance_seed: 2028628464
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cc01b2fa18483a7343c1aa74b203b3a2feb1220572f564f2983c478e75a8f2b1
- id: demo-box-37-free0
  path: free/demo-box-37-free0.mcap
  label: box
  instance: box-37
  kind: free-flight
  split: train
  seed: 1020589857
  params:
    instance_index: 37
    instance_seed: 4166316041
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 57abf94a0dfa5d1fc5258ffd30de90a5745a78820dbfdb77ba217421a9a11167
- id: demo-box-37-flown0
  path: flown/demo-box-37-flown0.mcap
  label: box
  instance: box-37
  kind: free-flight
  split: train
  seed: 2772340441
  params:
    instance_index: 37
    instance_seed: 4166316041
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0f61d437b0e8930022efd2a72f95f3fd97c3d12e92ea68aaa4cf53b413a3909e
- id: demo-box-38-free0
  path: free/demo-box-38-free0.mcap
  label: box
  instance: box-38
  kind: free-flight
  split: train
  seed: 2203340944
  params:
    instance_index: 38
    instance_seed: 1390159955
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4ff478b610abac1545b8969844e7b3e268263ecba2f12eaa3bb638d6a011a0b4
- id: demo-box-38-flown0
  path: flown/demo-box-38-flown0.mcap
  label: box
  instance: box-38
  kind: free-flight
  split: train
  seed: 2581726863
  params:
    instance_index: 38
    instance_seed: 1390159955
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 279b648d2c0d76e6aef3a54fe678f77280d3e924417dbb880cf481f302ecbbfe
- id: demo-box-39-free0
  path: free/demo-box-39-free0.mcap
  label: box
  instance: box-39
  kind: free-flight
  split: train
  seed: 1210509941
  params:
    instance_index: 39
    instance_seed: 1284878734
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 679686ecfdb9fd50c1e023a92ac88b8646a84117c344c65a7be0d8fc208b80c3
- id: demo-box-39-flown0
  path: flown/demo-box-39-flown0.mcap
  label: box
  instance: box-39
  kind: free-flight
  split: train
  seed: 1272632049
  params:
    instance_index: 39
    instance_seed: 1284878734
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e68d8ab519b094551e5ecf7feab055a16d3be025490846efc3cb710406a01757
- id: demo-box-40-free0
  path: free/demo-box-40-free0.mcap
  label: box
  instance: box-40
  kind: free-flight
  split: val
  seed: 3724975165
  params:
    instance_index: 40
    instance_seed: 1393523483
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6f38ed9b24b12245034fed22d409ff03223d5bd62943daeec2013bce2486388c
- id: demo-box-41-free0
  path: free/demo-box-41-free0.mcap
  label: box
  instance: box-41
  kind: free-flight
  split: val
  seed: 970565493
  params:
    instance_index: 41
    instance_seed: 3659499957
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e6fc6d1930e5a6c006db633fa6384df4d3c7e6452c4cb988440d879d74b8ed29
- id: demo-box-42-free0
  path: free/demo-box-42-free0.mcap
  label: box
  instance: box-42
  kind: free-flight
  split: val
  seed: 2385477028
  params:
    instance_index: 42
    instance_seed: 3352027439
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0754986d8a224b14149240b62be378f703168f86c098df15a17c117582b04029
- id: demo-box-43-free0
  path: free/demo-box-43-free0.mcap
  label: box
  instance: box-43
  kind: free-flight
  split: test
  seed: 4083503768
  params:
    instance_index: 43
    instance_seed: 2652832585
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1e5178907ed5135b343f79b988d9b3980db40f06730b897a54f72feb360c9337
- id: demo-box-44-free0
  path: free/demo-box-44-free0.mcap
  label: box
  instance: box-44
  kind: free-flight
  split: test
  seed: 584912517
  params:
    instance_index: 44
    instance_seed: 260563285
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 672ba549c0e1eb81d713049478a3ecaea884a5740ef246b82efb96ec64b4ca85
- id: demo-box-45-free0
  path: free/demo-box-45-free0.mcap
  label: box
  instance: box-45
  kind: free-flight
  split: test
  seed: 1983862606
  params:
    instance_index: 45
    instance_seed: 3660625987
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7f985e5b6183508f20fb6a7b0c605c3bdff74eb1fa8abbe905fed47782dca2f0
- id: demo-box-46-free0
  path: free/demo-box-46-free0.mcap
  label: box
  instance: box-46
  kind: free-flight
  split: test
  seed: 2425475063
  params:
    instance_index: 46
    instance_seed: 1246593101
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8dcbf74fdd1dd20c1078e3806a6887bd844b492e421835eb69d910a67022fa78
- id: demo-box-47-free0
  path: free/demo-box-47-free0.mcap
  label: box
  instance: box-47
  kind: free-flight
  split: test
  seed: 1211378073
  params:
    instance_index: 47
    instance_seed: 4078194285
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9640b4986eaaa31e372b3d51f58c567f34ab4fbcfd2822c95a5122cc72ffc0ba
- id: demo-circle-00-free0
  path: free/demo-circle-00-free0.mcap
  label: circle
  instance: circle-00
  kind: free-flight
  split: train
  seed: 2108817097
  params:
    instance_index: 0
    instance_seed: 3141116543
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0837c0351fb74aa2191d44db21c1b718b22ad5bd4ea88c5fa136b00e7dc276d0
- id: demo-circle-00-flown0
  path: flown/demo-circle-00-flown0.mcap
  label: circle
  instance: circle-00
  kind: free-flight
  split: train
  seed: 3562145393
  params:
    instance_index: 0
    instance_seed: 3141116543
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e3fa203954f3e4be64e91499ce110662f5eae2662a6ff6895f28b17e8e84df91
- id: demo-circle-01-free0
  path: free/demo-circle-01-free0.mcap
  label: circle
  instance: circle-01
  kind: free-flight
  split: train
  seed: 1032998148
  params:
    instance_index: 1
    instance_seed: 1961547765
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a6a3cac100d67e85f833f73dedd43b60c85b11cb0afce11b67e3cbafaa11aade
- id: demo-circle-01-flown0
  path: flown/demo-circle-01-flown0.mcap
  label: circle
  instance: circle-01
  kind: free-flight
  split: train
  seed: 814435987
  params:
    instance_index: 1
    instance_seed: 1961547765
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7724eda9df08589bee5b2b5aeccee7fd21c6529ef685eca4922e00a0b3d5a0ec
- id: demo-circle-02-free0
  path: free/demo-circle-02-free0.mcap
  label: circle
  instance: circle-02
  kind: free-flight
  split: train
  seed: 3553857461
  params:
    instance_index: 2
    instance_seed: 1425400168
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1fed0062272ce747425f983ddbbe30a3f21aefbc9b6aef1a58dedc3ad222d746
- id: demo-circle-02-flown0
  path: flown/demo-circle-02-flown0.mcap
  label: circle
  instance: circle-02
  kind: free-flight
  split: train
  seed: 2415998898
  params:
    instance_index: 2
    instance_seed: 1425400168
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 365ed07dd86b2806d28993593d188eb8d99b169eddd4beb412b26cda513f887d
- id: demo-circle-03-free0
  path: free/demo-circle-03-free0.mcap
  label: circle
  instance: circle-03
  kind: free-flight
  split: train
  seed: 401998136
  params:
    instance_index: 3
    instance_seed: 3842683572
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a1fb2533510672e917050f51330c72ebe106683d26150b528b0dd0dd266fec18
- id: demo-circle-03-flown0
  path: flown/demo-circle-03-flown0.mcap
  label: circle
  instance: circle-03
  kind: free-flight
  split: train
  seed: 1170368797
  params:
    instance_index: 3
    instance_seed: 3842683572
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 54f97fa625a1f171bbc18fe8b161d921e62d4ab2c7ffbc7a105302e2979a1d5b
- id: demo-circle-04-free0
  path: free/demo-circle-04-free0.mcap
  label: circle
  instance: circle-04
  kind: free-flight
  split: train
  seed: 601622750
  params:
    instance_index: 4
    instance_seed: 1670527063
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: cf2da8c2f942e62934dcd1a1008e4be41527ba5d88a9f83e4a0dcd816485e024
- id: demo-circle-04-flown0
  path: flown/demo-circle-04-flown0.mcap
  label: circle
  instance: circle-04
  kind: free-flight
  split: train
  seed: 55744361
  params:
    instance_index: 4
    instance_seed: 1670527063
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27df0ea650d8ac40d702f8db7629bd2ae997f13713636eb652b054fbb85f55f8
- id: demo-circle-05-free0
  path: free/demo-circle-05-free0.mcap
  label: circle
  instance: circle-05
  kind: free-flight
  split: train
  seed: 2649906692
  params:
    instance_index: 5
    instance_seed: 3608231367
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bf0d2de97a53269bc25c3ee4c13a4d6281dfd9420f794e10f8ff44072aa233f4
- id: demo-circle-05-flown0
  path: flown/demo-circle-05-flown0.mcap
  label: circle
  instance: circle-05
  kind: free-flight
  split: train
  seed: 4003272807
  params:
    instance_index: 5
    instance_seed: 3608231367
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: aca842be02d51cca0b7fed7994fd26d0b8c4a7d5a801c6a5e02e294eeea4d221
- id: demo-circle-06-free0
  path: free/demo-circle-06-free0.mcap
  label: circle
  instance: circle-06
  kind: free-flight
  split: train
  seed: 3646018527
  params:
    instance_index: 6
    instance_seed: 3276648838
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ae2badec3ba3d04ebc83b6bd8441d8840018b6ca99e1570ad78faeca5bc80c95
- id: demo-circle-06-flown0
  path: flown/demo-circle-06-flown0.mcap
  label: circle
  instance: circle-06
  kind: free-flight
  split: train
  seed: 325826646
  params:
    instance_index: 6
    instance_seed: 3276648838
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b9045d813a9d6191538ce4c815194d8936a730702dc001af9309bd0641428be4
- id: demo-circle-07-free0
  path: free/demo-circle-07-free0.mcap
  label: circle
  instance: circle-07
  kind: free-flight
  split: train
  seed: 4071315136
  params:
    instance_index: 7
    instance_seed: 184805226
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5dfcc4dfdcbb780b59dcca2d6a7083fe1edddd24a820bbaea25912af04441795
- id: demo-circle-07-flown0
  path: flown/demo-circle-07-flown0.mcap
  label: circle
  instance: circle-07
  kind: free-flight
  split: train
  seed: 3996771533
  params:
    instance_index: 7
    instance_seed: 184805226
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dbab80e1f50d940bbe93cb6f91059187f22e4d991c9855335a8f7ecafed081d2
- id: demo-circle-08-free0
  path: free/demo-circle-08-free0.mcap
  label: circle
  instance: circle-08
  kind: free-flight
  split: train
  seed: 3780969134
  params:
    instance_index: 8
    instance_seed: 2022842883
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4341d185d51ac683fbd6d956074ac0a88a13a34e00072a72fdae3b3f0732f599
- id: demo-circle-08-flown0
  path: flown/demo-circle-08-flown0.mcap
  label: circle
  instance: circle-08
  kind: free-flight
  split: train
  seed: 534165368
  params:
    instance_index: 8
    instance_seed: 2022842883
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f80e760a29f8c876448b6d72a65f9ef0e63338be33b541a7070d34bc14343b4d
- id: demo-circle-09-free0
  path: free/demo-circle-09-free0.mcap
  label: circle
  instance: circle-09
  kind: free-flight
  split: train
  seed: 1800045499
  params:
    instance_index: 9
    instance_seed: 3910515437
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0f735ff8f4bc23892ffaf1c07db42183bf255a75515f1c6138e8755808d84644
- id: demo-circle-09-flown0
  path: flown/demo-circle-09-flown0.mcap
  label: circle
  instance: circle-09
  kind: free-flight
  split: train
  seed: 2832005361
  params:
    instance_index: 9
    instance_seed: 3910515437
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b694a8b5d4da3ff75fe82f76f0e7cd00bbf7a8b93e9bf557aaf01b993e2b0738
- id: demo-circle-10-free0
  path: free/demo-circle-10-free0.mcap
  label: circle
  instance: circle-10
  kind: free-flight
  split: train
  seed: 1723426128
  params:
    instance_index: 10
    instance_seed: 898635748
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1963f1aa300f7eb41c6540e2993f0895d715d49be7d7ce64a94e0cda45645954
- id: demo-circle-10-flown0
  path: flown/demo-circle-10-flown0.mcap
  label: circle
  instance: circle-10
  kind: free-flight
  split: train
  seed: 4002712409
  params:
    instance_index: 10
    instance_seed: 898635748
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 124f81827f3c23bb97a12af39f5cbcecddb4f1936f64b43c50474e80e2786f6c
- id: demo-circle-11-free0
  path: free/demo-circle-11-free0.mcap
  label: circle
  instance: circle-11
  kind: free-flight
  split: train
  seed: 2948178082
  params:
    instance_index: 11
    instance_seed: 3592826079
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 77ae806561b947c2e0a55dc5d69767186a57c61735ddd970c38e2a2395e653c9
- id: demo-circle-11-flown0
  path: flown/demo-circle-11-flown0.mcap
  label: circle
  instance: circle-11
  kind: free-flight
  split: train
  seed: 1171869081
  params:
    instance_index: 11
    instance_seed: 3592826079
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b41d46f5ff4e327ec27b2653b98f1f96faad379e889a01fd488ce1329eac72a3
- id: demo-circle-12-free0
  path: free/demo-circle-12-free0.mcap
  label: circle
  instance: circle-12
  kind: free-flight
  split: train
  seed: 2297850113
  params:
    instance_index: 12
    instance_seed: 617897263
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4196df53918d89b951cad4d52a951fbefcf35a42c458f8794b7b41d18d6b5fa3
- id: demo-circle-12-flown0
  path: flown/demo-circle-12-flown0.mcap
  label: circle
  instance: circle-12
  kind: free-flight
  split: train
  seed: 3563758183
  params:
    instance_index: 12
    instance_seed: 617897263
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 707812dade2fcde5b0051c4080cac2449cce1d3f13853cec6edfc42bdd83e924
- id: demo-circle-13-free0
  path: free/demo-circle-13-free0.mcap
  label: circle
  instance: circle-13
  kind: free-flight
  split: train
  seed: 2283334333
  params:
    instance_index: 13
    instance_seed: 2720427543
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8afd89c232d06559c79062f6db7a479c4dada90edac3f69aab8efd5c553de5d5
- id: demo-circle-13-flown0
  path: flown/demo-circle-13-flown0.mcap
  label: circle
  instance: circle-13
  kind: free-flight
  split: train
  seed: 2317209965
  params:
    instance_index: 13
    instance_seed: 2720427543
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0f47bfc89b39b88b83ba0d5ee3560c1739fa855df5f9e96c73a9b3d39d9be53e
- id: demo-circle-14-free0
  path: free/demo-circle-14-free0.mcap
  label: circle
  instance: circle-14
  kind: free-flight
  split: train
  seed: 2688164883
  params:
    instance_index: 14
    instance_seed: 4241437344
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 96cbb1e1729312f9224ef03cd025f6feb1794ca1dae174ec085114732fcb3300
- id: demo-circle-14-flown0
  path: flown/demo-circle-14-flown0.mcap
  label: circle
  instance: circle-14
  kind: free-flight
  split: train
  seed: 2279005180
  params:
    instance_index: 14
    instance_seed: 4241437344
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1b93b63446fa399faa3e44d75de6c957ab3ff5dce08da5c9ee94878e34dda82c
- id: demo-circle-15-free0
  path: free/demo-circle-15-free0.mcap
  label: circle
  instance: circle-15
  kind: free-flight
  split: train
  seed: 3466020641
  params:
    instance_index: 15
    instance_seed: 1595111868
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2515401f7945dc0bb41dbd6703a42ae9cdd52015c1e949bac44a65dcd02a2c38
- id: demo-circle-15-flown0
  path: flown/demo-circle-15-flown0.mcap
  label: circle
  instance: circle-15
  kind: free-flight
  split: train
  seed: 2926277005
  params:
    instance_index: 15
    instance_seed: 1595111868
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4bb09e955bd3acb2179b6c7b0f5c5d7aed7a6dc3bdd93e593c509e54dd13e017
- id: demo-circle-16-free0
  path: free/demo-circle-16-free0.mcap
  label: circle
  instance: circle-16
  kind: free-flight
  split: train
  seed: 356169107
  params:
    instance_index: 16
    instance_seed: 1123224023
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3c5d703946bcb7d7a5ba63a849158c2f83d80c3a03eb8923df8bb4e882cbe03e
- id: demo-circle-16-flown0
  path: flown/demo-circle-16-flown0.mcap
  label: circle
  instance: circle-16
  kind: free-flight
  split: train
  seed: 3478604203
  params:
    instance_index: 16
    instance_seed: 1123224023
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 13443ef4f2cc7b44cb800d574712f45ec7f540339d1af7835d17b571738f8b80
- id: demo-circle-17-free0
  path: free/demo-circle-17-free0.mcap
  label: circle
  instance: circle-17
  kind: free-flight
  split: train
  seed: 1757663748
  params:
    instance_index: 17
    instance_seed: 1144490529
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5e8def63f23303559921f430285e41f5edfb291a8793367d2c7c98a8273ee4bf
- id: demo-circle-17-flown0
  path: flown/demo-circle-17-flown0.mcap
  label: circle
  instance: circle-17
  kind: free-flight
  split: train
  seed: 2600160583
  params:
    instance_index: 17
    instance_seed: 1144490529
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 64c2d535ac08c0a9813c9a29263d771238b33ec284fb9b86971e3e50f27961aa
- id: demo-circle-18-free0
  path: free/demo-circle-18-free0.mcap
  label: circle
  instance: circle-18
  kind: free-flight
  split: train
  seed: 1625181119
  params:
    instance_index: 18
    instance_seed: 628018005
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8306a98d4b374f8448dd8540fc7481dbb7884508f0095725fa8f38654626d830
- id: demo-circle-18-flown0
  path: flown/demo-circle-18-flown0.mcap
  label: circle
  instance: circle-18
  kind: free-flight
  split: train
  seed: 592346845
  params:
    instance_index: 18
    instance_seed: 628018005
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 06b2c11cb34925e84a370251ab269dc0b874a40f16861bc109178260b72ce3d3
- id: demo-circle-19-free0
  path: free/demo-circle-19-free0.mcap
  label: circle
  instance: circle-19
  kind: free-flight
  split: train
  seed: 936595333
  params:
    instance_index: 19
    instance_seed: 4085246292
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7e0a03f8de5b6878b2374c7cb8182807b17d95f7e1ae7ac819a092423620e105
- id: demo-circle-19-flown0
  path: flown/demo-circle-19-flown0.mcap
  label: circle
  instance: circle-19
  kind: free-flight
  split: train
  seed: 4096239500
  params:
    instance_index: 19
    instance_seed: 4085246292
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 44e015e9f3fbf06c04987573d8049826257f03cb9de94087816e5adecf87d169
- id: demo-circle-20-free0
  path: free/demo-circle-20-free0.mcap
  label: circle
  instance: circle-20
  kind: free-flight
  split: train
  seed: 3381466461
  params:
    instance_index: 20
    instance_seed: 4198043112
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f156bc8e0d1d8b2345ad50b306996704b03e975fd0ef25b7410e74d09147ba78
- id: demo-circle-20-flown0
  path: flown/demo-circle-20-flown0.mcap
  label: circle
  instance: circle-20
  kind: free-flight
  split: train
  seed: 4215768191
  params:
    instance_index: 20
    instance_seed: 4198043112
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a65768eaf4a1b10e9a0e91857226def592ade7d8009fdf94613af68c057b9bb9
- id: demo-circle-21-free0
  path: free/demo-circle-21-free0.mcap
  label: circle
  instance: circle-21
  kind: free-flight
  split: train
  seed: 2955907209
  params:
    instance_index: 21
    instance_seed: 2321835942
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 57ab6d34637c5b3059472415ea520d622fb893ded1b86d30b09db0dd28facb85
- id: demo-circle-21-flown0
  path: flown/demo-circle-21-flown0.mcap
  label: circle
  instance: circle-21
  kind: free-flight
  split: train
  seed: 706562036
  params:
    instance_index: 21
    instance_seed: 2321835942
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8d12a70bdacf9e9035e6f93370d99853507d96bc68e5ce7c63390858fb01a4f5
- id: demo-circle-22-free0
  path: free/demo-circle-22-free0.mcap
  label: circle
  instance: circle-22
  kind: free-flight
  split: train
  seed: 4126245342
  params:
    instance_index: 22
    instance_seed: 2272484642
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: afa0da93231332215a7dd8d543caecb7dbb2c625d02abb4e1161658163798548
- id: demo-circle-22-flown0
  path: flown/demo-circle-22-flown0.mcap
  label: circle
  instance: circle-22
  kind: free-flight
  split: train
  seed: 2876362538
  params:
    instance_index: 22
    instance_seed: 2272484642
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 57fa7fff1780a8f734ad02c37bd15382c1fea906cfcaf3beb21aac1b024b07ec
- id: demo-circle-23-free0
  path: free/demo-circle-23-free0.mcap
  label: circle
  instance: circle-23
  kind: free-flight
  split: train
  seed: 2759744400
  params:
    instance_index: 23
    instance_seed: 2462209636
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d908724752d8a54c1ec08c7f81d5b00fba78c49c6502ea37ce385a6665594f06
- id: demo-circle-23-flown0
  path: flown/demo-circle-23-flown0.mcap
  label: circle
  instance: circle-23
  kind: free-flight
  split: train
  seed: 2635373194
  params:
    instance_index: 23
    instance_seed: 2462209636
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d9dc71db91b4fa6c1ec607c3ef41a8d4b1593012bf9db275823f604babe0e119
- id: demo-circle-24-free0
  path: free/demo-circle-24-free0.mcap
  label: circle
  instance: circle-24
  kind: free-flight
  split: train
  seed: 3093312786
  params:
    instance_index: 24
    instance_seed: 2931719087
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8e48ef983012d015e3462baf9dc00e887527a07dcc895cad4274050dfc032993
- id: demo-circle-24-flown0
  path: flown/demo-circle-24-flown0.mcap
  label: circle
  instance: circle-24
  kind: free-flight
  split: train
  seed: 2410043035
  params:
    instance_index: 24
    instance_seed: 2931719087
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 63079a32933481b05d3d260a9f84a9e96571c60c3bb129f59b6b94622fc939f6
- id: demo-circle-25-free0
  path: free/demo-circle-25-free0.mcap
  label: circle
  instance: circle-25
  kind: free-flight
  split: train
  seed: 1453024810
  params:
    instance_index: 25
    instance_seed: 2586136889
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2ec42550f27fbb537f0c9e10300f5e3f708e8655ed1c571bb0f054cffdfe242b
- id: demo-circle-25-flown0
  path: flown/demo-circle-25-flown0.mcap
  label: circle
  instance: circle-25
  kind: free-flight
  split: train
  seed: 1724326496
  params:
    instance_index: 25
    instance_seed: 2586136889
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6d90f13b1532e3753baccade9538dadb963e3665da789050ca64efb3c887fd78
- id: demo-circle-26-free0
  path: free/demo-circle-26-free0.mcap
  label: circle
  instance: circle-26
  kind: free-flight
  split: train
  seed: 3329005191
  params:
    instance_index: 26
    instance_seed: 564774782
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7cb905c1ffa119ec23f12515f1fab309b36f1a63c4244e01535afede902c242a
- id: demo-circle-26-flown0
  path: flown/demo-circle-26-flown0.mcap
  label: circle
  instance: circle-26
  kind: free-flight
  split: train
  seed: 1212775805
  params:
    instance_index: 26
    instance_seed: 564774782
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ed3fa7344f94adb05d24b4de26c3cf1e30ed5341b486e8e41527e135fb279f5a
- id: demo-circle-27-free0
  path: free/demo-circle-27-free0.mcap
  label: circle
  instance: circle-27
  kind: free-flight
  split: train
  seed: 1512787468
  params:
    instance_index: 27
    instance_seed: 1923880585
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ce082c298d70cd122e904c76f6a3f1f5db141d3fef199babb4d1fe52f90b84bc
- id: demo-circle-27-flown0
  path: flown/demo-circle-27-flown0.mcap
  label: circle
  instance: circle-27
  kind: free-flight
  split: train
  seed: 596680728
  params:
    instance_index: 27
    instance_seed: 1923880585
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7a132b083be5ee0d27b0e93faaeb19b9198db18c92a4ffb55c69022ec7633149
- id: demo-circle-28-free0
  path: free/demo-circle-28-free0.mcap
  label: circle
  instance: circle-28
  kind: free-flight
  split: train
  seed: 1992084997
  params:
    instance_index: 28
    instance_seed: 360519305
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 69c73af50881965489b01ad750f622ecd6c72689f5c175badd66b848fb73453c
- id: demo-circle-28-flown0
  path: flown/demo-circle-28-flown0.mcap
  label: circle
  instance: circle-28
  kind: free-flight
  split: train
  seed: 2815333730
  params:
    instance_index: 28
    instance_seed: 360519305
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d3c856c2c25f36ad25376bc05aad344220efaf5a8817eebf5ac72126e99f37b1
- id: demo-circle-29-free0
  path: free/demo-circle-29-free0.mcap
  label: circle
  instance: circle-29
  kind: free-flight
  split: train
  seed: 1255978736
  params:
    instance_index: 29
    instance_seed: 3216661420
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a3c6015db4134fd1e995b325307c855b5a4e4ce352d173bb270da05ee36cd1ad
- id: demo-circle-29-flown0
  path: flown/demo-circle-29-flown0.mcap
  label: circle
  instance: circle-29
  kind: free-flight
  split: train
  seed: 2440865047
  params:
    instance_index: 29
    instance_seed: 3216661420
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 33333c9c95433feab00bdf2a9ee0e4d970dfdc7760acf66211777908fdc1142a
- id: demo-circle-30-free0
  path: free/demo-circle-30-free0.mcap
  label: circle
  instance: circle-30
  kind: free-flight
  split: train
  seed: 2582543112
  params:
    instance_index: 30
    instance_seed: 1841964142
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 279deaa07ba231ca5f892f972be13d829fa53227adfce8ed7e022a0ad71a25b4
- id: demo-circle-30-flown0
  path: flown/demo-circle-30-flown0.mcap
  label: circle
  instance: circle-30
  kind: free-flight
  split: train
  seed: 2623362478
  params:
    instance_index: 30
    instance_seed: 1841964142
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ffd7b6bd92fb5d0b1274fcaf650337ca87cc28e3f30ca97488b07be2d48f230c
- id: demo-circle-31-free0
  path: free/demo-circle-31-free0.mcap
  label: circle
  instance: circle-31
  kind: free-flight
  split: train
  seed: 1043533292
  params:
    instance_index: 31
    instance_seed: 2389849702
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 951b292543d68208fe157b60c36f1238b4eb2b40995c832e8284225f5fb27ef8
- id: demo-circle-31-flown0
  path: flown/demo-circle-31-flown0.mcap
  label: circle
  instance: circle-31
  kind: free-flight
  split: train
  seed: 365845762
  params:
    instance_index: 31
    instance_seed: 2389849702
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5a0cc3a360db70bbf2d80990e9e592bf2bbd207a8538f00e38b0b1f348dd2184
- id: demo-circle-32-free0
  path: free/demo-circle-32-free0.mcap
  label: circle
  instance: circle-32
  kind: free-flight
  split: train
  seed: 2700640929
  params:
    instance_index: 32
    instance_seed: 2454611994
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e1cd0e47034fbc52de8aa857010217b292a222e299a5d6463b1ccacb57d2b319
- id: demo-circle-32-flown0
  path: flown/demo-circle-32-flown0.mcap
  label: circle
  instance: circle-32
  kind: free-flight
  split: train
  seed: 3462481711
  params:
    instance_index: 32
    instance_seed: 2454611994
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 30f6c1eaa08a5c0b5a65822441725a00bf37158d84f37369c7d9a6cdebbe3ec3
- id: demo-circle-33-free0
  path: free/demo-circle-33-free0.mcap
  label: circle
  instance: circle-33
  kind: free-flight
  split: train
  seed: 1066655376
  params:
    instance_index: 33
    instance_seed: 1195703528
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f9bf8b57a56c93a00c3cf3aeaf35705178129a1d569c080cacf6c5960f5bb07e
- id: demo-circle-33-flown0
  path: flown/demo-circle-33-flown0.mcap
  label: circle
  instance: circle-33
  kind: free-flight
  split: train
  seed: 3409619254
  params:
    instance_index: 33
    instance_seed: 1195703528
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 08aac7ef9acfaea7a61d5b87b5c8005345541563c1746023a19575e5fb342244
- id: demo-circle-34-free0
  path: free/demo-circle-34-free0.mcap
  label: circle
  instance: circle-34
  kind: free-flight
  split: train
  seed: 3559988812
  params:
    instance_index: 34
    instance_seed: 2442890036
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3c46468e0e93bf7bebf3a507a4df5a4e341324332f1eb952022b924b84418e47
- id: demo-circle-34-flown0
  path: flown/demo-circle-34-flown0.mcap
  label: circle
  instance: circle-34
  kind: free-flight
  split: train
  seed: 2013778359
  params:
    instance_index: 34
    instance_seed: 2442890036
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 420579d2ad57c07a9c19fe24120ee210a15872e159aaf3beae3fec5e99bc1bc0
- id: demo-circle-35-free0
  path: free/demo-circle-35-free0.mcap
  label: circle
  instance: circle-35
  kind: free-flight
  split: train
  seed: 2754402590
  params:
    instance_index: 35
    instance_seed: 1987368352
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d2755870ca2884d15b8683d452a80f4ee6f37c5d02bc379411fc4dc2abc30268
- id: demo-circle-35-flown0
  path: flown/demo-circle-35-flown0.mcap
  label: circle
  instance: circle-35
  kind: free-flight
  split: train
  seed: 1372310032
  params:
    instance_index: 35
    instance_seed: 1987368352
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9a287a7cdfe5cd5fb71afb6e4b711ac33bc9182fc71d9daf52635bbbbdb96be7
- id: demo-circle-36-free0
  path: free/demo-circle-36-free0.mcap
  label: circle
  instance: circle-36
  kind: free-flight
  split: train
  seed: 3262727466
  params:
    instance_index: 36
    instance_seed: 1975300362
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a88a475fda66a7f27984a2b6ae08ba51fb058f153839d71ee86b1d6c5eb3e85d
- id: demo-circle-36-flown0
  path: flown/demo-circle-36-flown0.mcap
  label: circle
  instance: circle-36
  kind: free-flight
  split: train
  seed: 2157574723
  params:
    instance_index: 36
    instance_seed: 1975300362
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5f224c0d1af851a93afa17030e55112f33b1eb6222cffc4f63102c52457448c8
- id: demo-circle-37-free0
  path: free/demo-circle-37-free0.mcap
  label: circle
  instance: circle-37
  kind: free-flight
  split: train
  seed: 1982487125
  params:
    instance_index: 37
    instance_seed: 4156301513
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5110f74bff0c4496d7dc50bdbb5cc0236d34058630dc8c742a26537ba75a7982
- id: demo-circle-37-flown0
  path: flown/demo-circle-37-flown0.mcap
  label: circle
  instance: circle-37
  kind: free-flight
  split: train
  seed: 804853953
  params:
    instance_index: 37
    instance_seed: 4156301513
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: df509615bb0fb7d81ff85b839f9b2870d6b36ffba4e2fa907a5df4179b5cf4a5
- id: demo-circle-38-free0
  path: free/demo-circle-38-free0.mcap
  label: circle
  instance: circle-38
  kind: free-flight
  split: train
  seed: 3856267614
  params:
    instance_index: 38
    instance_seed: 2100181339
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a6add19f40ba26cd87646af02fb255f008cb53ea98c2cd5a6ca32be66865f86f
- id: demo-circle-38-flown0
  path: flown/demo-circle-38-flown0.mcap
  label: circle
  instance: circle-38
  kind: free-flight
  split: train
  seed: 2957860491
  params:
    instance_index: 38
    instance_seed: 2100181339
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 671a14f5a6ca28aa209bcf901278274df92f8a857ebc70b593b3e49ef7d601f4
- id: demo-circle-39-free0
  path: free/demo-circle-39-free0.mcap
  label: circle
  instance: circle-39
  kind: free-flight
  split: train
  seed: 4144705437
  params:
    instance_index: 39
    instance_seed: 3133246557
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ecb52b7f2bdc07ed6034c4c623bcce58e61ad95430b698c0a5bda5ea78af390c
- id: demo-circle-39-flown0
  path: flown/demo-circle-39-flown0.mcap
  label: circle
  instance: circle-39
  kind: free-flight
  split: train
  seed: 4030307652
  params:
    instance_index: 39
    instance_seed: 3133246557
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2761a55be2d1cb65fea64fc9a3cfbbc3ec4e443aa2092b05d57449b876dc3a49
- id: demo-circle-40-free0
  path: free/demo-circle-40-free0.mcap
  label: circle
  instance: circle-40
  kind: free-flight
  split: val
  seed: 2635615103
  params:
    instance_index: 40
    instance_seed: 751238784
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c73990a5c14fe2d4e19436e0c7de8bf0d2be764097e7bb8b66c7dcfe46e3a48b
- id: demo-circle-41-free0
  path: free/demo-circle-41-free0.mcap
  label: circle
  instance: circle-41
  kind: free-flight
  split: val
  seed: 3928506573
  params:
    instance_index: 41
    instance_seed: 145448507
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bcb2ccbd743041a586b9c501d92fe6863e0ca16d44e8d87967391c033c917e4e
- id: demo-circle-42-free0
  path: free/demo-circle-42-free0.mcap
  label: circle
  instance: circle-42
  kind: free-flight
  split: val
  seed: 797888127
  params:
    instance_index: 42
    instance_seed: 3896973400
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ee7daacd73e43242510bda69aa5205bd9063a39a096dddafd026531f47365fca
- id: demo-circle-43-free0
  path: free/demo-circle-43-free0.mcap
  label: circle
  instance: circle-43
  kind: free-flight
  split: test
  seed: 2733060408
  params:
    instance_index: 43
    instance_seed: 4072990479
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 418270938f55c546ebc05c2006ee36fabddaaae7bbdd6e207bdc93720ad288f7
- id: demo-circle-44-free0
  path: free/demo-circle-44-free0.mcap
  label: circle
  instance: circle-44
  kind: free-flight
  split: test
  seed: 3442666261
  params:
    instance_index: 44
    instance_seed: 1467129153
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9757d8a7c6eadc504b07102e743a64c0027da84351670b16da97d979e29b495e
- id: demo-circle-45-free0
  path: free/demo-circle-45-free0.mcap
  label: circle
  instance: circle-45
  kind: free-flight
  split: test
  seed: 343510437
  params:
    instance_index: 45
    instance_seed: 1286091339
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 451081904539554a4c50e11735d65c91eb54c4c1cccee0729652d9765ae4802c
- id: demo-circle-46-free0
  path: free/demo-circle-46-free0.mcap
  label: circle
  instance: circle-46
  kind: free-flight
  split: test
  seed: 693524471
  params:
    instance_index: 46
    instance_seed: 2648089133
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 86ba32c36a388a9239b8175f15ecbf0812faf09aa43591299c0c1c9f5ed44ee8
- id: demo-circle-47-free0
  path: free/demo-circle-47-free0.mcap
  label: circle
  instance: circle-47
  kind: free-flight
  split: test
  seed: 3980321076
  params:
    instance_index: 47
    instance_seed: 4058835499
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ba55c0d6324c21ea1306b0338b311be6cf94df65efa5096bc77a3810c222d50f
- id: demo-rectangle-00-free0
  path: free/demo-rectangle-00-free0.mcap
  label: rectangle
  instance: rectangle-00
  kind: free-flight
  split: train
  seed: 1703403571
  params:
    instance_index: 0
    instance_seed: 2613022947
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 128c25dd3d10f4812cb4e3eefeecfd61280eb57f38e494b805dbcbddf0d1d84b
- id: demo-rectangle-00-flown0
  path: flown/demo-rectangle-00-flown0.mcap
  label: rectangle
  instance: rectangle-00
  kind: free-flight
  split: train
  seed: 1970496709
  params:
    instance_index: 0
    instance_seed: 2613022947
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 353e53fe7c0b83f91835ae927662e22ab964a50c4167ff637fa61c94490b59e8
- id: demo-rectangle-01-free0
  path: free/demo-rectangle-01-free0.mcap
  label: rectangle
  instance: rectangle-01
  kind: free-flight
  split: train
  seed: 2878171766
  params:
    instance_index: 1
    instance_seed: 3679268941
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e72d8b798c29b6e12cfab71f0ba08a4091934cc741cbd96c930f72585c74c8a1
- id: demo-rectangle-01-flown0
  path: flown/demo-rectangle-01-flown0.mcap
  label: rectangle
  instance: rectangle-01
  kind: free-flight
  split: train
  seed: 3723081862
  params:
    instance_index: 1
    instance_seed: 3679268941
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 021fb8e2e0ed8406f2ef37f550765f7d60016ba915efe6a3ed9da89fe076a9e3
- id: demo-rectangle-02-free0
  path: free/demo-rectangle-02-free0.mcap
  label: rectangle
  instance: rectangle-02
  kind: free-flight
  split: train
  seed: 2727791854
  params:
    instance_index: 2
    instance_seed: 3170341645
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27d7ad2f047df7f3ac7b17085f81b3e72528c3eb6ecb76e4bd8f17cd1eb579e8
- id: demo-rectangle-02-flown0
  path: flown/demo-rectangle-02-flown0.mcap
  label: rectangle
  instance: rectangle-02
  kind: free-flight
  split: train
  seed: 4224491693
  params:
    instance_index: 2
    instance_seed: 3170341645
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4286798ac8cbf32522ed550b0d9b544b23e381cd1da278a90b5cd032c9c49bde
- id: demo-rectangle-03-free0
  path: free/demo-rectangle-03-free0.mcap
  label: rectangle
  instance: rectangle-03
  kind: free-flight
  split: train
  seed: 1019891363
  params:
    instance_index: 3
    instance_seed: 2997468713
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5cf644e01053f0d3e9f7cb8b6295dbcf1f13734e213be683e838aadb918ca72e
- id: demo-rectangle-03-flown0
  path: flown/demo-rectangle-03-flown0.mcap
  label: rectangle
  instance: rectangle-03
  kind: free-flight
  split: train
  seed: 1836855520
  params:
    instance_index: 3
    instance_seed: 2997468713
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1bf1303f7bedf7692a0306d44e0de99399ad6dcdbf0a5055470c99e4b7d0eeee
- id: demo-rectangle-04-free0
  path: free/demo-rectangle-04-free0.mcap
  label: rectangle
  instance: rectangle-04
  kind: free-flight
  split: train
  seed: 2352137173
  params:
    instance_index: 4
    instance_seed: 2298030710
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4c73637d35e0b2afba5683fabba52bb60e1a1324da092932871dd736aeff99df
- id: demo-rectangle-04-flown0
  path: flown/demo-rectangle-04-flown0.mcap
  label: rectangle
  instance: rectangle-04
  kind: free-flight
  split: train
  seed: 2558694746
  params:
    instance_index: 4
    instance_seed: 2298030710
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 126dd83d06138d5c1726be056a21e5dac8035ab6c28f8f1c6ed6643110e611b8
- id: demo-rectangle-05-free0
  path: free/demo-rectangle-05-free0.mcap
  label: rectangle
  instance: rectangle-05
  kind: free-flight
  split: train
  seed: 3308103480
  params:
    instance_index: 5
    instance_seed: 2975998657
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 10c1b269b18ecb0ae2e291177fa67a8679f09c34ef269cf066e84ec9a9b69b10
- id: demo-rectangle-05-flown0
  path: flown/demo-rectangle-05-flown0.mcap
  label: rectangle
  instance: rectangle-05
  kind: free-flight
  split: train
  seed: 1733789993
  params:
    instance_index: 5
    instance_seed: 2975998657
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e0d4ef51ee98feb600c980d3463ac13734beea3429d732d5957f099a78de64ae
- id: demo-rectangle-06-free0
  path: free/demo-rectangle-06-free0.mcap
  label: rectangle
  instance: rectangle-06
  kind: free-flight
  split: train
  seed: 2567764264
  params:
    instance_index: 6
    instance_seed: 1912161888
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1defcd9a15796820e8cae9d13feb1e707172db09fe2332d1cae10b6d57f73b09
- id: demo-rectangle-06-flown0
  path: flown/demo-rectangle-06-flown0.mcap
  label: rectangle
  instance: rectangle-06
  kind: free-flight
  split: train
  seed: 2087568064
  params:
    instance_index: 6
    instance_seed: 1912161888
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: da561873184a5c540af7d076fe72536ba070a4f5d9aab0f341f815f096da5263
- id: demo-rectangle-07-free0
  path: free/demo-rectangle-07-free0.mcap
  label: rectangle
  instance: rectangle-07
  kind: free-flight
  split: train
  seed: 939840058
  params:
    instance_index: 7
    instance_seed: 2829527381
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d7130dd2361856cad72f4d19144709e6189d4213a0919fdb5dd29c0ea7218101
- id: demo-rectangle-07-flown0
  path: flown/demo-rectangle-07-flown0.mcap
  label: rectangle
  instance: rectangle-07
  kind: free-flight
  split: train
  seed: 1123954794
  params:
    instance_index: 7
    instance_seed: 2829527381
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4edef52a613b179fe1da6fc43878ca0caf68d5ef88ed01784e25a3672b82b879
- id: demo-rectangle-08-free0
  path: free/demo-rectangle-08-free0.mcap
  label: rectangle
  instance: rectangle-08
  kind: free-flight
  split: train
  seed: 674830169
  params:
    instance_index: 8
    instance_seed: 1513406984
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ce16009f4054f04473beaed0aa34e13c3cb21c34175de626c4b17348f8b46663
- id: demo-rectangle-08-flown0
  path: flown/demo-rectangle-08-flown0.mcap
  label: rectangle
  instance: rectangle-08
  kind: free-flight
  split: train
  seed: 1042129669
  params:
    instance_index: 8
    instance_seed: 1513406984
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8bf97d83f2cfa70fee9b38176282a7e17ce3e6bdc298d0c79611d24ac982d6f2
- id: demo-rectangle-09-free0
  path: free/demo-rectangle-09-free0.mcap
  label: rectangle
  instance: rectangle-09
  kind: free-flight
  split: train
  seed: 1602196023
  params:
    instance_index: 9
    instance_seed: 112866602
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7043c4438f2de080a6bed2737560d12134543457213bb530f2f8d011fca60443
- id: demo-rectangle-09-flown0
  path: flown/demo-rectangle-09-flown0.mcap
  label: rectangle
  instance: rectangle-09
  kind: free-flight
  split: train
  seed: 638785350
  params:
    instance_index: 9
    instance_seed: 112866602
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ad1cbdf12fec30de3a7b988a7f9699f717785d14f515f04f479c77531ab163ca
- id: demo-rectangle-10-free0
  path: free/demo-rectangle-10-free0.mcap
  label: rectangle
  instance: rectangle-10
  kind: free-flight
  split: train
  seed: 3247230071
  params:
    instance_index: 10
    instance_seed: 4028328772
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: aaf66453d6583d98532d6f192254e9c7c73bcb393d390f8be46af556a0099da7
- id: demo-rectangle-10-flown0
  path: flown/demo-rectangle-10-flown0.mcap
  label: rectangle
  instance: rectangle-10
  kind: free-flight
  split: train
  seed: 3571572370
  params:
    instance_index: 10
    instance_seed: 4028328772
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: da173fb2c429061b971320aeb18a0e06381635fbc74f5150ee3e194fe75da378
- id: demo-rectangle-11-free0
  path: free/demo-rectangle-11-free0.mcap
  label: rectangle
  instance: rectangle-11
  kind: free-flight
  split: train
  seed: 415652182
  params:
    instance_index: 11
    instance_seed: 2764162875
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1b2df7836c51b81868f40bbec442533aa45983325e27765206eaa2816bba5110
- id: demo-rectangle-11-flown0
  path: flown/demo-rectangle-11-flown0.mcap
  label: rectangle
  instance: rectangle-11
  kind: free-flight
  split: train
  seed: 1798174132
  params:
    instance_index: 11
    instance_seed: 2764162875
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5cbaf76a5e28e05104f4456b62d39cc6a9ab47df336277cf3649d76db280522a
- id: demo-rectangle-12-free0
  path: free/demo-rectangle-12-free0.mcap
  label: rectangle
  instance: rectangle-12
  kind: free-flight
  split: train
  seed: 3539330621
  params:
    instance_index: 12
    instance_seed: 2212146841
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27d76b62e20496dd4b40055dde6558c766c9b9c1bc52bef65b23540537f53472
- id: demo-rectangle-12-flown0
  path: flown/demo-rectangle-12-flown0.mcap
  label: rectangle
  instance: rectangle-12
  kind: free-flight
  split: train
  seed: 1124270172
  params:
    instance_index: 12
    instance_seed: 2212146841
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 31de03ec680953494e4e69452f7b6aba574a4b1a185ea738e85dd42d092f0456
- id: demo-rectangle-13-free0
  path: free/demo-rectangle-13-free0.mcap
  label: rectangle
  instance: rectangle-13
  kind: free-flight
  split: train
  seed: 278589915
  params:
    instance_index: 13
    instance_seed: 1219174208
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f94fea28e1d3c9916c6eac716ce2dc292b8c7cbe6d697ed9263ae5ecc9e58952
- id: demo-rectangle-13-flown0
  path: flown/demo-rectangle-13-flown0.mcap
  label: rectangle
  instance: rectangle-13
  kind: free-flight
  split: train
  seed: 1849835686
  params:
    instance_index: 13
    instance_seed: 1219174208
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2ba4f1c29fa8a3c0415316563c34196e77850def0497c22935ae3878bb65e598
- id: demo-rectangle-14-free0
  path: free/demo-rectangle-14-free0.mcap
  label: rectangle
  instance: rectangle-14
  kind: free-flight
  split: train
  seed: 2621425341
  params:
    instance_index: 14
    instance_seed: 845058081
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7d68b6b561f88cb8f1ad5506ddd08adb418d849de79b623cb855cc38f4e54c2f
- id: demo-rectangle-14-flown0
  path: flown/demo-rectangle-14-flown0.mcap
  label: rectangle
  instance: rectangle-14
  kind: free-flight
  split: train
  seed: 3139032276
  params:
    instance_index: 14
    instance_seed: 845058081
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 805aad03759752d63cd49b0ef8930c5d996676782f12e2c7858c2298855d4e64
- id: demo-rectangle-15-free0
  path: free/demo-rectangle-15-free0.mcap
  label: rectangle
  instance: rectangle-15
  kind: free-flight
  split: train
  seed: 1266660793
  params:
    instance_index: 15
    instance_seed: 3304971268
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: da94b66f1bd2026da4dc77cb8fae100afe6923d50a42b21c5d44231be6a8d31b
- id: demo-rectangle-15-flown0
  path: flown/demo-rectangle-15-flown0.mcap
  label: rectangle
  instance: rectangle-15
  kind: free-flight
  split: train
  seed: 4049773884
  params:
    instance_index: 15
    instance_seed: 3304971268
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dd775b39f2df5b483818bad53e2e7f6e4308e1650983c56e6495e539000a27c9
- id: demo-rectangle-16-free0
  path: free/demo-rectangle-16-free0.mcap
  label: rectangle
  instance: rectangle-16
  kind: free-flight
  split: train
  seed: 1042275264
  params:
    instance_index: 16
    instance_seed: 643314579
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 32dbbc1f8b9877209335eae0298a4845d0811b0760ac4fe1238f7942407bb1f7
- id: demo-rectangle-16-flown0
  path: flown/demo-rectangle-16-flown0.mcap
  label: rectangle
  instance: rectangle-16
  kind: free-flight
  split: train
  seed: 3338046858
  params:
    instance_index: 16
    instance_seed: 643314579
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c63e5062bd1324b58967db90ebeab93be1cae0bc658e0de88d20e3233f61179a
- id: demo-rectangle-17-free0
  path: free/demo-rectangle-17-free0.mcap
  label: rectangle
  instance: rectangle-17
  kind: free-flight
  split: train
  seed: 936742167
  params:
    instance_index: 17
    instance_seed: 2420588202
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 98da56167235d60791757043778a7f3550c50358651c8bb0857cf58726a617d2
- id: demo-rectangle-17-flown0
  path: flown/demo-rectangle-17-flown0.mcap
  label: rectangle
  instance: rectangle-17
  kind: free-flight
  split: train
  seed: 3780808473
  params:
    instance_index: 17
    instance_seed: 2420588202
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 635fddcb63d31b4deee074d1ac08568ae15071d6cd628d8c13c1d3fe9ba24047
- id: demo-rectangle-18-free0
  path: free/demo-rectangle-18-free0.mcap
  label: rectangle
  instance: rectangle-18
  kind: free-flight
  split: train
  seed: 2275308765
  params:
    instance_index: 18
    instance_seed: 453490645
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 27bdc4ecc71aee97e09713a39013fef1ec7ee03b8d7da0d80b66891e946f2e6c
- id: demo-rectangle-18-flown0
  path: flown/demo-rectangle-18-flown0.mcap
  label: rectangle
  instance: rectangle-18
  kind: free-flight
  split: train
  seed: 1046495443
  params:
    instance_index: 18
    instance_seed: 453490645
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ae6e81f6ae51d1b884a004a12004bd74d9e2ef7c67ab632f56f958d10b75eacf
- id: demo-rectangle-19-free0
  path: free/demo-rectangle-19-free0.mcap
  label: rectangle
  instance: rectangle-19
  kind: free-flight
  split: train
  seed: 2933560174
  params:
    instance_index: 19
    instance_seed: 3998318534
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c1191f0e89d4b7d5fdd0c77f4c53cb4eec47bb7651c7e610e9389161e5ba71e4
- id: demo-rectangle-19-flown0
  path: flown/demo-rectangle-19-flown0.mcap
  label: rectangle
  instance: rectangle-19
  kind: free-flight
  split: train
  seed: 2730032768
  params:
    instance_index: 19
    instance_seed: 3998318534
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2277dde94f35847d3964fcaf3526ac3697e0209f70d24ce56a2c133a8fa15e50
- id: demo-rectangle-20-free0
  path: free/demo-rectangle-20-free0.mcap
  label: rectangle
  instance: rectangle-20
  kind: free-flight
  split: train
  seed: 3551087919
  params:
    instance_index: 20
    instance_seed: 836807846
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e1a03b0f84fb2634585d1954bcafec3d6f6a6f8e1a61f4a045c79909b5cc1b1f
- id: demo-rectangle-20-flown0
  path: flown/demo-rectangle-20-flown0.mcap
  label: rectangle
  instance: rectangle-20
  kind: free-flight
  split: train
  seed: 2247537225
  params:
    instance_index: 20
    instance_seed: 836807846
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 326708474404148bf1e4734a546640569e981c6e6a99e91a6efbda62b8aa5436
- id: demo-rectangle-21-free0
  path: free/demo-rectangle-21-free0.mcap
  label: rectangle
  instance: rectangle-21
  kind: free-flight
  split: train
  seed: 1967284971
  params:
    instance_index: 21
    instance_seed: 1652650018
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 38f0aa7269b97981c98a5a09491c75056a21ddff2fbec071980d4f4274a4b645
- id: demo-rectangle-21-flown0
  path: flown/demo-rectangle-21-flown0.mcap
  label: rectangle
  instance: rectangle-21
  kind: free-flight
  split: train
  seed: 3595492716
  params:
    instance_index: 21
    instance_seed: 1652650018
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: efa108c0150f971831af5f06fdc19ae47cd37e6ad534cb12036f92b425eb1cf4
- id: demo-rectangle-22-free0
  path: free/demo-rectangle-22-free0.mcap
  label: rectangle
  instance: rectangle-22
  kind: free-flight
  split: train
  seed: 380499107
  params:
    instance_index: 22
    instance_seed: 1111791252
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 82a682133fa2676b8dd15037d8952cdc4991feb1bdb8e1da08882c48de8a5642
- id: demo-rectangle-22-flown0
  path: flown/demo-rectangle-22-flown0.mcap
  label: rectangle
  instance: rectangle-22
  kind: free-flight
  split: train
  seed: 1418283968
  params:
    instance_index: 22
    instance_seed: 1111791252
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6557bd180dc56d06b2fbcd6fd127df4e3bbb8aa0155114177a5afbfce9f3a902
- id: demo-rectangle-23-free0
  path: free/demo-rectangle-23-free0.mcap
  label: rectangle
  instance: rectangle-23
  kind: free-flight
  split: train
  seed: 3194612903
  params:
    instance_index: 23
    instance_seed: 3977156005
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: faf7d890b00d4834c314c2b75dda90cf84090b5ee59fe7c9306d7bbc15f22349
- id: demo-rectangle-23-flown0
  path: flown/demo-rectangle-23-flown0.mcap
  label: rectangle
  instance: rectangle-23
  kind: free-flight
  split: train
  seed: 1303892749
  params:
    instance_index: 23
    instance_seed: 3977156005
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f425fda8a02e7669ac6ac9ead13551c4a6501d3dd3f8ee472201e7bba62b626d
- id: demo-rectangle-24-free0
  path: free/demo-rectangle-24-free0.mcap
  label: rectangle
  instance: rectangle-24
  kind: free-flight
  split: train
  seed: 2207553601
  params:
    instance_index: 24
    instance_seed: 2915575706
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dc42882088ae45127fa6a83e839ab83b1495295dc34fcbf3e07a072d95fb308c
- id: demo-rectangle-24-flown0
  path: flown/demo-rectangle-24-flown0.mcap
  label: rectangle
  instance: rectangle-24
  kind: free-flight
  split: train
  seed: 699860366
  params:
    instance_index: 24
    instance_seed: 2915575706
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fce242446a5a7a8ffdcdbc2faa5e49bd731102586560a681743e3f003afa91b3
- id: demo-rectangle-25-free0
  path: free/demo-rectangle-25-free0.mcap
  label: rectangle
  instance: rectangle-25
  kind: free-flight
  split: train
  seed: 2469945981
  params:
    instance_index: 25
    instance_seed: 3326498632
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9a9679c7fcb945e9b450601909209f69139336f1fb1aade2ce789f533724c4a5
- id: demo-rectangle-25-flown0
  path: flown/demo-rectangle-25-flown0.mcap
  label: rectangle
  instance: rectangle-25
  kind: free-flight
  split: train
  seed: 796414800
  params:
    instance_index: 25
    instance_seed: 3326498632
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d866f04fb8c79c5f48ac6264c248c2d960c36ccf23e5e0f41b547f74b29cb114
- id: demo-rectangle-26-free0
  path: free/demo-rectangle-26-free0.mcap
  label: rectangle
  instance: rectangle-26
  kind: free-flight
  split: train
  seed: 744727075
  params:
    instance_index: 26
    instance_seed: 30083976
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: aec34cec8c5a81f2ae01e13f23e045ee50845b3e0685199edfd3ef3f7d627ceb
- id: demo-rectangle-26-flown0
  path: flown/demo-rectangle-26-flown0.mcap
  label: rectangle
  instance: rectangle-26
  kind: free-flight
  split: train
  seed: 1335904176
  params:
    instance_index: 26
    instance_seed: 30083976
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7837391cb6cff8d526f9c67e4bc3b1511c4b73ac18c71cd8d9bac4e691578240
- id: demo-rectangle-27-free0
  path: free/demo-rectangle-27-free0.mcap
  label: rectangle
  instance: rectangle-27
  kind: free-flight
  split: train
  seed: 473650140
  params:
    instance_index: 27
    instance_seed: 663899376
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b3a5be8ddcee4032de0864c91ec3e37f5d9835869b9d952f8459043351b23706
- id: demo-rectangle-27-flown0
  path: flown/demo-rectangle-27-flown0.mcap
  label: rectangle
  instance: rectangle-27
  kind: free-flight
  split: train
  seed: 3686461533
  params:
    instance_index: 27
    instance_seed: 663899376
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7749ea78a230b1e58c3d606b61065eedbc3459a97119eb38f24ce22a1d6c175d
- id: demo-rectangle-28-free0
  path: free/demo-rectangle-28-free0.mcap
  label: rectangle
  instance: rectangle-28
  kind: free-flight
  split: train
  seed: 1292175369
  params:
    instance_index: 28
    instance_seed: 2896803068
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 225593cc203890de4bac3a93c79ddd32398006262552b0d7581a6931b94a739e
- id: demo-rectangle-28-flown0
  path: flown/demo-rectangle-28-flown0.mcap
  label: rectangle
  instance: rectangle-28
  kind: free-flight
  split: train
  seed: 1643202388
  params:
    instance_index: 28
    instance_seed: 2896803068
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d934f917c660c16f2e37e21e60e81261171ea049d5a173ca20854533735ce312
- id: demo-rectangle-29-free0
  path: free/demo-rectangle-29-free0.mcap
  label: rectangle
  instance: rectangle-29
  kind: free-flight
  split: train
  seed: 392294453
  params:
    instance_index: 29
    instance_seed: 1527272399
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1ecd988cb93d1f9663999b62da19b065ed7e29ebff5086c807ffd04fa9b19086
- id: demo-rectangle-29-flown0
  path: flown/demo-rectangle-29-flown0.mcap
  label: rectangle
  instance: rectangle-29
  kind: free-flight
  split: train
  seed: 1201662128
  params:
    instance_index: 29
    instance_seed: 1527272399
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bd241924e7bd046791199983f03aff9155cd760566d774a50da3f6a068c70eea
- id: demo-rectangle-30-free0
  path: free/demo-rectangle-30-free0.mcap
  label: rectangle
  instance: rectangle-30
  kind: free-flight
  split: train
  seed: 3708641853
  params:
    instance_index: 30
    instance_seed: 3067809905
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 399bc8fd48e5defcf39857e8587007b286412d402826b37b0685cb30c6d6342f
- id: demo-rectangle-30-flown0
  path: flown/demo-rectangle-30-flown0.mcap
  label: rectangle
  instance: rectangle-30
  kind: free-flight
  split: train
  seed: 670478810
  params:
    instance_index: 30
    instance_seed: 3067809905
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5588ae113b9bb17f74251fbeb944f5393e4e0a837e54cf33b51693777a5d1973
- id: demo-rectangle-31-free0
  path: free/demo-rectangle-31-free0.mcap
  label: rectangle
  instance: rectangle-31
  kind: free-flight
  split: train
  seed: 1767584035
  params:
    instance_index: 31
    instance_seed: 3779315933
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ea521fe711e0d69ad7da16efad71a06212c25f7068f62d73448b1da8085b79a1
- id: demo-rectangle-31-flown0
  path: flown/demo-rectangle-31-flown0.mcap
  label: rectangle
  instance: rectangle-31
  kind: free-flight
  split: train
  seed: 140769842
  params:
    instance_index: 31
    instance_seed: 3779315933
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 30bd3efa7bd8a85108d40ff61b0363fb2a79b2af333b0d08530e5737e919b217
- id: demo-rectangle-32-free0
  path: free/demo-rectangle-32-free0.mcap
  label: rectangle
  instance: rectangle-32
  kind: free-flight
  split: train
  seed: 2599271510
  params:
    instance_index: 32
    instance_seed: 3109509372
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: aea34cb849ec605dc302ac0756712a03c9605abba1151e4827b67f89342b35dc
- id: demo-rectangle-32-flown0
  path: flown/demo-rectangle-32-flown0.mcap
  label: rectangle
  instance: rectangle-32
  kind: free-flight
  split: train
  seed: 3405958650
  params:
    instance_index: 32
    instance_seed: 3109509372
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bef2e7ec899346d61e54567277ade63603b05c67982b69ed193c13db5589fde7
- id: demo-rectangle-33-free0
  path: free/demo-rectangle-33-free0.mcap
  label: rectangle
  instance: rectangle-33
  kind: free-flight
  split: train
  seed: 3249356177
  params:
    instance_index: 33
    instance_seed: 152072060
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: de4714dc96458d4326f534d971187a3f4b27991f035adbfdcf49588b067a6f35
- id: demo-rectangle-33-flown0
  path: flown/demo-rectangle-33-flown0.mcap
  label: rectangle
  instance: rectangle-33
  kind: free-flight
  split: train
  seed: 2163334182
  params:
    instance_index: 33
    instance_seed: 152072060
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a275917f1657fe13e85a9a553bd3bd47a9eae52e4484ce117f79ecb64eef4cdb
- id: demo-rectangle-34-free0
  path: free/demo-rectangle-34-free0.mcap
  label: rectangle
  instance: rectangle-34
  kind: free-flight
  split: train
  seed: 2181674541
  params:
    instance_index: 34
    instance_seed: 3018677623
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: faa18613a6de8bac774ce66c8bd10761cfa6114b0257e9eaaa66805a220069ad
- id: demo-rectangle-34-flown0
  path: flown/demo-rectangle-34-flown0.mcap
  label: rectangle
  instance: rectangle-34
  kind: free-flight
  split: train
  seed: 2983537883
  params:
    instance_index: 34
    instance_seed: 3018677623
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 35276f084aa9fb2ef8493a5beb54d2d5dc8dbd8f67c40e0bd4ded82160f88e47
- id: demo-rectangle-35-free0
  path: free/demo-rectangle-35-free0.mcap
  label: rectangle
  instance: rectangle-35
  kind: free-flight
  split: train
  seed: 4203647593
  params:
    instance_index: 35
    instance_seed: 167849865
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ed15a2648d5043834addc39a2c3261912a848bc6bd9f570b6dcd0f9c028335fe
- id: demo-rectangle-35-flown0
  path: flown/demo-rectangle-35-flown0.mcap
  label: rectangle
  instance: rectangle-35
  kind: free-flight
  split: train
  seed: 839724354
  params:
    instance_index: 35
    instance_seed: 167849865
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 232c1a306413cc0512d7b2fcb94ca85ba62f299bc0eeb978dc26a653861687fd
- id: demo-rectangle-36-free0
  path: free/demo-rectangle-36-free0.mcap
  label: rectangle
  instance: rectangle-36
  kind: free-flight
  split: train
  seed: 417001011
  params:
    instance_index: 36
    instance_seed: 2225923576
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 76d24451c2aa1b7954b295e3e4a688a38f2f2543cb6ce8268e615c49581b5f97
- id: demo-rectangle-36-flown0
  path: flown/demo-rectangle-36-flown0.mcap
  label: rectangle
  instance: rectangle-36
  kind: free-flight
  split: train
  seed: 3107626451
  params:
    instance_index: 36
    instance_seed: 2225923576
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2882b074511d67cbc21874c768b80d81607135dda8625da76541ba562f147364
- id: demo-rectangle-37-free0
  path: free/demo-rectangle-37-free0.mcap
  label: rectangle
  instance: rectangle-37
  kind: free-flight
  split: train
  seed: 3649102987
  params:
    instance_index: 37
    instance_seed: 16338009
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 653a5ce7817c84c902de9e7e9432e10a130f9a5f9c417c15e86e2e0b84a90a5b
- id: demo-rectangle-37-flown0
  path: flown/demo-rectangle-37-flown0.mcap
  label: rectangle
  instance: rectangle-37
  kind: free-flight
  split: train
  seed: 834284441
  params:
    instance_index: 37
    instance_seed: 16338009
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 37b88056005cbb827a254724c1fdad7db31d413d00e6329b4fbc7e5068bee04a
- id: demo-rectangle-38-free0
  path: free/demo-rectangle-38-free0.mcap
  label: rectangle
  instance: rectangle-38
  kind: free-flight
  split: train
  seed: 871335303
  params:
    instance_index: 38
    instance_seed: 3394362230
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e6395b40247b79217a80bcaa95b0632ba5832cdeda3651e2f5cfe9fe1fec8de5
- id: demo-rectangle-38-flown0
  path: flown/demo-rectangle-38-flown0.mcap
  label: rectangle
  instance: rectangle-38
  kind: free-flight
  split: train
  seed: 3109669587
  params:
    instance_index: 38
    instance_seed: 3394362230
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b0305169d66aafc692af2fc0cb466c38aa008bbe89eef2790e45519268ba66b8
- id: demo-rectangle-39-free0
  path: free/demo-rectangle-39-free0.mcap
  label: rectangle
  instance: rectangle-39
  kind: free-flight
  split: train
  seed: 675048701
  params:
    instance_index: 39
    instance_seed: 4139348307
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e879fb9b6f921da025b364bb5064f0726a451700c3c9dc2077ae484290ac9ec2
- id: demo-rectangle-39-flown0
  path: flown/demo-rectangle-39-flown0.mcap
  label: rectangle
  instance: rectangle-39
  kind: free-flight
  split: train
  seed: 2360582595
  params:
    instance_index: 39
    instance_seed: 4139348307
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f8b054c704cab9d22415efec401a2181f8e357f826e6798162172bebdf759202
- id: demo-rectangle-40-free0
  path: free/demo-rectangle-40-free0.mcap
  label: rectangle
  instance: rectangle-40
  kind: free-flight
  split: val
  seed: 532923079
  params:
    instance_index: 40
    instance_seed: 3922273928
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 18ba27a8419a66cedd39447f895bd0be7138cd00a3c33feacd1489db842975f8
- id: demo-rectangle-41-free0
  path: free/demo-rectangle-41-free0.mcap
  label: rectangle
  instance: rectangle-41
  kind: free-flight
  split: val
  seed: 607166514
  params:
    instance_index: 41
    instance_seed: 3979796060
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 257a4f4fe79d8c313763bcec8fdad37c45369faaebc44c45b4ce187f787b5079
- id: demo-rectangle-42-free0
  path: free/demo-rectangle-42-free0.mcap
  label: rectangle
  instance: rectangle-42
  kind: free-flight
  split: val
  seed: 1463117716
  params:
    instance_index: 42
    instance_seed: 3611926
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f680e049120b0f1d19f902fb4410fbd8e93e05c64ab1dae0f8612242025ed835
- id: demo-rectangle-43-free0
  path: free/demo-rectangle-43-free0.mcap
  label: rectangle
  instance: rectangle-43
  kind: free-flight
  split: test
  seed: 730591150
  params:
    instance_index: 43
    instance_seed: 2849651000
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: dd56a7188ee77a0dd698c0853c555492c43071222fa0e23b488382e9a1702118
- id: demo-rectangle-44-free0
  path: free/demo-rectangle-44-free0.mcap
  label: rectangle
  instance: rectangle-44
  kind: free-flight
  split: test
  seed: 806169881
  params:
    instance_index: 44
    instance_seed: 3269295806
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5dea3a54c2e0019aa24a2c84f08a56094982bfb9d6e079571d9b9f6ebbd3478f
- id: demo-rectangle-45-free0
  path: free/demo-rectangle-45-free0.mcap
  label: rectangle
  instance: rectangle-45
  kind: free-flight
  split: test
  seed: 2048521172
  params:
    instance_index: 45
    instance_seed: 2492777636
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e274f7ec59482991af35ff71292550d172bd9b69da959b430a2eb05363a5fd39
- id: demo-rectangle-46-free0
  path: free/demo-rectangle-46-free0.mcap
  label: rectangle
  instance: rectangle-46
  kind: free-flight
  split: test
  seed: 1067452534
  params:
    instance_index: 46
    instance_seed: 3138490391
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8b2abb9e0136611d141854d740e0b2dea9b09b84a8c4aa0dc68af28dca7eed22
- id: demo-rectangle-47-free0
  path: free/demo-rectangle-47-free0.mcap
  label: rectangle
  instance: rectangle-47
  kind: free-flight
  split: test
  seed: 1822567211
  params:
    instance_index: 47
    instance_seed: 1902321371
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 477980c390d1f9480c9771fb5ab56a5a024f71bd649068228fd760f18cdb61e7
- id: demo-mug-00-free0
  path: free/demo-mug-00-free0.mcap
  label: mug
  instance: mug-00
  kind: free-flight
  split: train
  seed: 793340062
  params:
    instance_index: 0
    instance_seed: 1874364848
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 987b198ad69191f36ff1d5242c9691b1910f155db62bf3d45adfcc28d2dd8332
- id: demo-mug-00-flown0
  path: flown/demo-mug-00-flown0.mcap
  label: mug
  instance: mug-00
  kind: free-flight
  split: train
  seed: 718437766
  params:
    instance_index: 0
    instance_seed: 1874364848
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 80c40ecea1488dbb72c9113589c6fe66ad2e198c845bd2bad73de5c8c84ba196
- id: demo-mug-01-free0
  path: free/demo-mug-01-free0.mcap
  label: mug
  instance: mug-01
  kind: free-flight
  split: train
  seed: 123164341
  params:
    instance_index: 1
    instance_seed: 2040376534
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 156405f5fa0cadff8ff0bf44beb1f0defe2b4d4cabe7bd79c18574b7a32a1d5d
- id: demo-mug-01-flown0
  path: flown/demo-mug-01-flown0.mcap
  label: mug
  instance: mug-01
  kind: free-flight
  split: train
  seed: 969514727
  params:
    instance_index: 1
    instance_seed: 2040376534
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 82a67197b9ab82628bbbf8b2c448b561fc776bc7974ec574f2b808accffa0910
- id: demo-mug-02-free0
  path: free/demo-mug-02-free0.mcap
  label: mug
  instance: mug-02
  kind: free-flight
  split: train
  seed: 2699223131
  params:
    instance_index: 2
    instance_seed: 366692492
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: de6327d40f69586f07c4a338e75100fdf8cd22918833c4d8daf3cbdbe763befb
- id: demo-mug-02-flown0
  path: flown/demo-mug-02-flown0.mcap
  label: mug
  instance: mug-02
  kind: free-flight
  split: train
  seed: 1550514319
  params:
    instance_index: 2
    instance_seed: 366692492
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ad043044418e052be5475a0fc62cdaa1e79aec310dff0c207632ca8482a10c3a
- id: demo-mug-03-free0
  path: free/demo-mug-03-free0.mcap
  label: mug
  instance: mug-03
  kind: free-flight
  split: train
  seed: 2676526782
  params:
    instance_index: 3
    instance_seed: 3971982538
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8d16e1f3ac3f924eb77e5f06464575875cb4b8bc2e75fa4d446b02ece4b19c22
- id: demo-mug-03-flown0
  path: flown/demo-mug-03-flown0.mcap
  label: mug
  instance: mug-03
  kind: free-flight
  split: train
  seed: 4037508151
  params:
    instance_index: 3
    instance_seed: 3971982538
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e5854557d32973f317c0f9643de6cefe3cf879ed0b9f446b8baf7b7fd8cbac34
- id: demo-mug-04-free0
  path: free/demo-mug-04-free0.mcap
  label: mug
  instance: mug-04
  kind: free-flight
  split: train
  seed: 2393829814
  params:
    instance_index: 4
    instance_seed: 990236870
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c2eec2b951cfe0837720e1ce788ac0fe2764406a6c427075dadf6aa00210ab37
- id: demo-mug-04-flown0
  path: flown/demo-mug-04-flown0.mcap
  label: mug
  instance: mug-04
  kind: free-flight
  split: train
  seed: 1334451635
  params:
    instance_index: 4
    instance_seed: 990236870
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e42c90d611169d6b85357ebeaca7e5ea7e48966736b1dcc9fdceac946851199e
- id: demo-mug-05-free0
  path: free/demo-mug-05-free0.mcap
  label: mug
  instance: mug-05
  kind: free-flight
  split: train
  seed: 1377073089
  params:
    instance_index: 5
    instance_seed: 1462329772
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c142a19c2f2643d339f2b70ec9800a404291ccad1d72d664a03ab7f6279e1d5e
- id: demo-mug-05-flown0
  path: flown/demo-mug-05-flown0.mcap
  label: mug
  instance: mug-05
  kind: free-flight
  split: train
  seed: 2495856827
  params:
    instance_index: 5
    instance_seed: 1462329772
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: bce8932218cad6c4eccbdda7bce35faac74dce2b0bc646c48b84cc8b052dc721
- id: demo-mug-06-free0
  path: free/demo-mug-06-free0.mcap
  label: mug
  instance: mug-06
  kind: free-flight
  split: train
  seed: 4104377161
  params:
    instance_index: 6
    instance_seed: 1183529152
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4c31e58b67da37ead3c74373c14ceffd1d672c9354cf0595cf87e37241112cf7
- id: demo-mug-06-flown0
  path: flown/demo-mug-06-flown0.mcap
  label: mug
  instance: mug-06
  kind: free-flight
  split: train
  seed: 2933236334
  params:
    instance_index: 6
    instance_seed: 1183529152
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 00758a7203d15ec42e8dd02f5acc6652c02bcc9574420e6a2e72e0c888a678b1
- id: demo-mug-07-free0
  path: free/demo-mug-07-free0.mcap
  label: mug
  instance: mug-07
  kind: free-flight
  split: train
  seed: 1828337231
  params:
    instance_index: 7
    instance_seed: 3025282531
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f5d315d86a3f8ee4d8870ae4402ab0836e8b8b46f4f3041806198112bfbc7886
- id: demo-mug-07-flown0
  path: flown/demo-mug-07-flown0.mcap
  label: mug
  instance: mug-07
  kind: free-flight
  split: train
  seed: 2453290474
  params:
    instance_index: 7
    instance_seed: 3025282531
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c73074ba2ba3efbeab0d6f99678a7a93036d02b74c737312cb037244049489a2
- id: demo-mug-08-free0
  path: free/demo-mug-08-free0.mcap
  label: mug
  instance: mug-08
  kind: free-flight
  split: train
  seed: 1242284661
  params:
    instance_index: 8
    instance_seed: 2780732122
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a771b2dcd5733276abb4e37b7546f7d37876f1e342af5e1bd8b697dd397bde95
- id: demo-mug-08-flown0
  path: flown/demo-mug-08-flown0.mcap
  label: mug
  instance: mug-08
  kind: free-flight
  split: train
  seed: 15203127
  params:
    instance_index: 8
    instance_seed: 2780732122
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 130523a0108dad3c800b48d9e0981e7981866c30b971de1ad0f0dad3421f0e25
- id: demo-mug-09-free0
  path: free/demo-mug-09-free0.mcap
  label: mug
  instance: mug-09
  kind: free-flight
  split: train
  seed: 1263726152
  params:
    instance_index: 9
    instance_seed: 4009347464
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: af4ca0e9bc7b46e58fdaa238df8ecf9db631e3437055f2674c362ea32cb1d180
- id: demo-mug-09-flown0
  path: flown/demo-mug-09-flown0.mcap
  label: mug
  instance: mug-09
  kind: free-flight
  split: train
  seed: 3798695279
  params:
    instance_index: 9
    instance_seed: 4009347464
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 01e74f419076af2fe21776d4625f577092be3f8150f89a565a75f99bf961ce4c
- id: demo-mug-10-free0
  path: free/demo-mug-10-free0.mcap
  label: mug
  instance: mug-10
  kind: free-flight
  split: train
  seed: 3664884179
  params:
    instance_index: 10
    instance_seed: 257272862
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d9b880fe647c3677dd9c734cf24f3952dd912cc2ac7987b41ff35dab90fb61a1
- id: demo-mug-10-flown0
  path: flown/demo-mug-10-flown0.mcap
  label: mug
  instance: mug-10
  kind: free-flight
  split: train
  seed: 3660490415
  params:
    instance_index: 10
    instance_seed: 257272862
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d39a96a2d6b37fcec8d93e5a3f7387cd1559753492213ac348d6964038c7996e
- id: demo-mug-11-free0
  path: free/demo-mug-11-free0.mcap
  label: mug
  instance: mug-11
  kind: free-flight
  split: train
  seed: 3518065935
  params:
    instance_index: 11
    instance_seed: 3451736609
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 44a2ad1f575bd95b52914caa6a98229f09ee8b2e8504ba8c909b9c750c74ff7a
- id: demo-mug-11-flown0
  path: flown/demo-mug-11-flown0.mcap
  label: mug
  instance: mug-11
  kind: free-flight
  split: train
  seed: 3541667549
  params:
    instance_index: 11
    instance_seed: 3451736609
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 3f7c9062c2c999eba0a8e195600039987c1b936463234612b265861f583bfc55
- id: demo-mug-12-free0
  path: free/demo-mug-12-free0.mcap
  label: mug
  instance: mug-12
  kind: free-flight
  split: train
  seed: 3146741334
  params:
    instance_index: 12
    instance_seed: 805456399
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 72f748a4940a86ae3eb04c181224f280655bc450badb71bb59bfe170fed8a773
- id: demo-mug-12-flown0
  path: flown/demo-mug-12-flown0.mcap
  label: mug
  instance: mug-12
  kind: free-flight
  split: train
  seed: 196645422
  params:
    instance_index: 12
    instance_seed: 805456399
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fa46c2f9e4e067c463459e11444a44e01b3223882e24208c08472894c574614d
- id: demo-mug-13-free0
  path: free/demo-mug-13-free0.mcap
  label: mug
  instance: mug-13
  kind: free-flight
  split: train
  seed: 3743510777
  params:
    instance_index: 13
    instance_seed: 7084590
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7240d3da4e2ed880e48d6ddba641eaf66492436c74e180a0da690a984c45874c
- id: demo-mug-13-flown0
  path: flown/demo-mug-13-flown0.mcap
  label: mug
  instance: mug-13
  kind: free-flight
  split: train
  seed: 1367136685
  params:
    instance_index: 13
    instance_seed: 7084590
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ace2729c1dac54dfbf8a2d399bbda04253c95d2ddc9ec63275e011fb5389f6d4
- id: demo-mug-14-free0
  path: free/demo-mug-14-free0.mcap
  label: mug
  instance: mug-14
  kind: free-flight
  split: train
  seed: 1006678642
  params:
    instance_index: 14
    instance_seed: 2541369640
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 485d7566528cc516732686289c2f4f61c5752dcb104faf03eb980a247801d9b6
- id: demo-mug-14-flown0
  path: flown/demo-mug-14-flown0.mcap
  label: mug
  instance: mug-14
  kind: free-flight
  split: train
  seed: 247682739
  params:
    instance_index: 14
    instance_seed: 2541369640
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 98f1486483ab9e3a011f9ef88ecf8816ea3955f0da183ab58c807e557997deaf
- id: demo-mug-15-free0
  path: free/demo-mug-15-free0.mcap
  label: mug
  instance: mug-15
  kind: free-flight
  split: train
  seed: 3679190427
  params:
    instance_index: 15
    instance_seed: 2802911343
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 518a6eb81b6df49319cd442d0a28a0bdaeb0386a0183d60fa9c25832025f7765
- id: demo-mug-15-flown0
  path: flown/demo-mug-15-flown0.mcap
  label: mug
  instance: mug-15
  kind: free-flight
  split: train
  seed: 2822786863
  params:
    instance_index: 15
    instance_seed: 2802911343
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 80f0be450ef46d9eb4b9b59fc4bf6f36c9996acaa325d5f05630cb61854c1e7d
- id: demo-mug-16-free0
  path: free/demo-mug-16-free0.mcap
  label: mug
  instance: mug-16
  kind: free-flight
  split: train
  seed: 1771421604
  params:
    instance_index: 16
    instance_seed: 32690671
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 9127e1fd24ea4a04e445c337863fa360d2258124c15b8b463ebc4ce28279fe6e
- id: demo-mug-16-flown0
  path: flown/demo-mug-16-flown0.mcap
  label: mug
  instance: mug-16
  kind: free-flight
  split: train
  seed: 3543468728
  params:
    instance_index: 16
    instance_seed: 32690671
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 291cd75012ea96576aeb93bb759c6366deab8751c2015233a24d4440b445a0f5
- id: demo-mug-17-free0
  path: free/demo-mug-17-free0.mcap
  label: mug
  instance: mug-17
  kind: free-flight
  split: train
  seed: 383336799
  params:
    instance_index: 17
    instance_seed: 2748174309
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b424e01ed8eb5473b9e8872f3839f0fd94b9766cf75a3f062bc430918f86a7c6
- id: demo-mug-17-flown0
  path: flown/demo-mug-17-flown0.mcap
  label: mug
  instance: mug-17
  kind: free-flight
  split: train
  seed: 2384565590
  params:
    instance_index: 17
    instance_seed: 2748174309
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ae4855bbfb493b8de104b725250be7336e12b393f1e544e66a178eaff19f72dd
- id: demo-mug-18-free0
  path: free/demo-mug-18-free0.mcap
  label: mug
  instance: mug-18
  kind: free-flight
  split: train
  seed: 1278688181
  params:
    instance_index: 18
    instance_seed: 535906497
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2afef60b8395a22d8cfd6d7e29b8cb82b92f62d32ccab6ebdda4bff44500367d
- id: demo-mug-18-flown0
  path: flown/demo-mug-18-flown0.mcap
  label: mug
  instance: mug-18
  kind: free-flight
  split: train
  seed: 4017145445
  params:
    instance_index: 18
    instance_seed: 535906497
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7d6960ee7ca4d78704272c28ef41426aff7c61a455cc31de381f96183ddd1ff8
- id: demo-mug-19-free0
  path: free/demo-mug-19-free0.mcap
  label: mug
  instance: mug-19
  kind: free-flight
  split: train
  seed: 2752077557
  params:
    instance_index: 19
    instance_seed: 966908759
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: da0c9a518dfef07eff06d908d08eadd31d33543ece184a80742d4f64e91e2891
- id: demo-mug-19-flown0
  path: flown/demo-mug-19-flown0.mcap
  label: mug
  instance: mug-19
  kind: free-flight
  split: train
  seed: 3510098282
  params:
    instance_index: 19
    instance_seed: 966908759
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 959d1fabd84ed579c68947cb8149018e53141742a53d2354040ca6c708346d66
- id: demo-mug-20-free0
  path: free/demo-mug-20-free0.mcap
  label: mug
  instance: mug-20
  kind: free-flight
  split: train
  seed: 3893285935
  params:
    instance_index: 20
    instance_seed: 3092640225
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4580d59f529353c3f235797db5a84da82a610f7b9d283a6965b43fddae4dcc32
- id: demo-mug-20-flown0
  path: flown/demo-mug-20-flown0.mcap
  label: mug
  instance: mug-20
  kind: free-flight
  split: train
  seed: 513655505
  params:
    instance_index: 20
    instance_seed: 3092640225
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 31cbd8bdca9216576c6570bdbf9f1c167da5948bc325c5583bdd7cf889703697
- id: demo-mug-21-free0
  path: free/demo-mug-21-free0.mcap
  label: mug
  instance: mug-21
  kind: free-flight
  split: train
  seed: 2695534139
  params:
    instance_index: 21
    instance_seed: 2293405397
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 375a8504518309c410342ad2eda6aa33bd54a7815043226b85567822284b20c9
- id: demo-mug-21-flown0
  path: flown/demo-mug-21-flown0.mcap
  label: mug
  instance: mug-21
  kind: free-flight
  split: train
  seed: 2001928823
  params:
    instance_index: 21
    instance_seed: 2293405397
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: d9ae366d6a23b4912fd1e9c3a2871285b05ac14ebc02f7d0e6ffb5f89efbe349
- id: demo-mug-22-free0
  path: free/demo-mug-22-free0.mcap
  label: mug
  instance: mug-22
  kind: free-flight
  split: train
  seed: 2931041756
  params:
    instance_index: 22
    instance_seed: 343847258
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 6e41c26739bfdfb1e12aec6bf4e48605c27c9b9b2dc9f2a58657ffb25095620b
- id: demo-mug-22-flown0
  path: flown/demo-mug-22-flown0.mcap
  label: mug
  instance: mug-22
  kind: free-flight
  split: train
  seed: 1559294578
  params:
    instance_index: 22
    instance_seed: 343847258
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 81538e96e325a7e35fd5da091d4e67866278570e50ca9d5bb541dc6dea35f03a
- id: demo-mug-23-free0
  path: free/demo-mug-23-free0.mcap
  label: mug
  instance: mug-23
  kind: free-flight
  split: train
  seed: 3933856637
  params:
    instance_index: 23
    instance_seed: 3738368953
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: afa46b5dc3034dd9efb3357b105fdbf79106d3c1da87c8a803b4380d32b7483f
- id: demo-mug-23-flown0
  path: flown/demo-mug-23-flown0.mcap
  label: mug
  instance: mug-23
  kind: free-flight
  split: train
  seed: 1912440994
  params:
    instance_index: 23
    instance_seed: 3738368953
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 7bc2d4f302d7ce39ec96c93849857883e3e9ee0c80718683eacb93d39be4443d
- id: demo-mug-24-free0
  path: free/demo-mug-24-free0.mcap
  label: mug
  instance: mug-24
  kind: free-flight
  split: train
  seed: 274176653
  params:
    instance_index: 24
    instance_seed: 225949632
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 86d71b22b34f81f37b7c5836ffbf3b31bd3a66efc84eec2514763d77375bc1fc
- id: demo-mug-24-flown0
  path: flown/demo-mug-24-flown0.mcap
  label: mug
  instance: mug-24
  kind: free-flight
  split: train
  seed: 3240689314
  params:
    instance_index: 24
    instance_seed: 225949632
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8c182d4cf7cdf66a3a60f96a599a7aac17ad47e9b159cc8f197ba19b1a95839c
- id: demo-mug-25-free0
  path: free/demo-mug-25-free0.mcap
  label: mug
  instance: mug-25
  kind: free-flight
  split: train
  seed: 4178362169
  params:
    instance_index: 25
    instance_seed: 964874940
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e698afac960aca6d6c5c4c6163586d4ca6e25cdc91eb17c85137924b5c5fc17f
- id: demo-mug-25-flown0
  path: flown/demo-mug-25-flown0.mcap
  label: mug
  instance: mug-25
  kind: free-flight
  split: train
  seed: 2983742316
  params:
    instance_index: 25
    instance_seed: 964874940
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: c17bbe5aeed3bc860df180c6af170ff83a90b8de1e4eadd71dbbe65adc226905
- id: demo-mug-26-free0
  path: free/demo-mug-26-free0.mcap
  label: mug
  instance: mug-26
  kind: free-flight
  split: train
  seed: 1033316705
  params:
    instance_index: 26
    instance_seed: 3071329476
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ed0e19d78c7d90cd65b5755dbdacc4691d03d60c51c75af18bc34b9c365d0b1d
- id: demo-mug-26-flown0
  path: flown/demo-mug-26-flown0.mcap
  label: mug
  instance: mug-26
  kind: free-flight
  split: train
  seed: 1464831093
  params:
    instance_index: 26
    instance_seed: 3071329476
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 41745130f4411faaec81afffdb89cc7a697e4f3449a2b43cd5fa205e52a9b94b
- id: demo-mug-27-free0
  path: free/demo-mug-27-free0.mcap
  label: mug
  instance: mug-27
  kind: free-flight
  split: train
  seed: 2015800170
  params:
    instance_index: 27
    instance_seed: 4142385972
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0446efe26055de29513707e3273325d4afd17f26950cb8ff8d2d75d337c2e813
- id: demo-mug-27-flown0
  path: flown/demo-mug-27-flown0.mcap
  label: mug
  instance: mug-27
  kind: free-flight
  split: train
  seed: 1919042939
  params:
    instance_index: 27
    instance_seed: 4142385972
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0ccc146ecbbcc50586b923ac0be9bb06a2dcbd2dab791cdc27d08cd29737f66a
- id: demo-mug-28-free0
  path: free/demo-mug-28-free0.mcap
  label: mug
  instance: mug-28
  kind: free-flight
  split: train
  seed: 3699042820
  params:
    instance_index: 28
    instance_seed: 4190252131
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8b638bedbbd54e9be5a059a3f9aca7dd793060407dbf9dfcf63200386cc72a93
- id: demo-mug-28-flown0
  path: flown/demo-mug-28-flown0.mcap
  label: mug
  instance: mug-28
  kind: free-flight
  split: train
  seed: 4018438690
  params:
    instance_index: 28
    instance_seed: 4190252131
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2a7a04114f8b6b114f9717e618275ef00ff715a10c4853f368b405e7f9d79b2b
- id: demo-mug-29-free0
  path: free/demo-mug-29-free0.mcap
  label: mug
  instance: mug-29
  kind: free-flight
  split: train
  seed: 609934045
  params:
    instance_index: 29
    instance_seed: 3742412642
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 1e9d02981e1f5990b08afbbc5ce26572ab1c9764c556ce94484445c346eaafda
- id: demo-mug-29-flown0
  path: flown/demo-mug-29-flown0.mcap
  label: mug
  instance: mug-29
  kind: free-flight
  split: train
  seed: 2726134521
  params:
    instance_index: 29
    instance_seed: 3742412642
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f5c0a4615c09da0ac91c75f01e885d6c5ece630dbc1b610eb4d392a90eeea549
- id: demo-mug-30-free0
  path: free/demo-mug-30-free0.mcap
  label: mug
  instance: mug-30
  kind: free-flight
  split: train
  seed: 824527921
  params:
    instance_index: 30
    instance_seed: 2091018010
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2b8658349fa9e8daa665200894fbb5112dbfaf4577c1bb772521ed4e0172e902
- id: demo-mug-30-flown0
  path: flown/demo-mug-30-flown0.mcap
  label: mug
  instance: mug-30
  kind: free-flight
  split: train
  seed: 1013471939
  params:
    instance_index: 30
    instance_seed: 2091018010
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0a4b57eec695b596ed71239926210a4d6debb4d25ea011fb523a6aace7932a76
- id: demo-mug-31-free0
  path: free/demo-mug-31-free0.mcap
  label: mug
  instance: mug-31
  kind: free-flight
  split: train
  seed: 3939311608
  params:
    instance_index: 31
    instance_seed: 50226967
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 57abc9221832bdb1310ba4ddf711105d8ed4e5b3eb1fcdaba897a10248e753e6
- id: demo-mug-31-flown0
  path: flown/demo-mug-31-flown0.mcap
  label: mug
  instance: mug-31
  kind: free-flight
  split: train
  seed: 3554519066
  params:
    instance_index: 31
    instance_seed: 50226967
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 29c8be2658107815ce7721aa0b258cf7bd62ec1605346d1dc86ddaad169143dd
- id: demo-mug-32-free0
  path: free/demo-mug-32-free0.mcap
  label: mug
  instance: mug-32
  kind: free-flight
  split: train
  seed: 1302258407
  params:
    instance_index: 32
    instance_seed: 1977066673
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b6d520cc23eb258f6c17865fd28f406ac43e5ab27705f19bb26c75339a5ca774
- id: demo-mug-32-flown0
  path: flown/demo-mug-32-flown0.mcap
  label: mug
  instance: mug-32
  kind: free-flight
  split: train
  seed: 3772026740
  params:
    instance_index: 32
    instance_seed: 1977066673
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 5dc311308e5770f4599baf92d4ba3653a8719f951f485e437762a7c0df303416
- id: demo-mug-33-free0
  path: free/demo-mug-33-free0.mcap
  label: mug
  instance: mug-33
  kind: free-flight
  split: train
  seed: 1452617026
  params:
    instance_index: 33
    instance_seed: 1148703375
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: decc4f689e0a2712d92b0c1a29a0da806e1d53ae1b4650b9e9adb3ac5be84279
- id: demo-mug-33-flown0
  path: flown/demo-mug-33-flown0.mcap
  label: mug
  instance: mug-33
  kind: free-flight
  split: train
  seed: 3908934095
  params:
    instance_index: 33
    instance_seed: 1148703375
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 0d676611bd9fa84929499fef49fb01776d73b57d42c90758de14cea91ae71eab
- id: demo-mug-34-free0
  path: free/demo-mug-34-free0.mcap
  label: mug
  instance: mug-34
  kind: free-flight
  split: train
  seed: 3829410591
  params:
    instance_index: 34
    instance_seed: 1178271492
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f0b73c9a4a538e140c31ada0467fea5695c2943ab4639305f0a7e0beb62e3ca8
- id: demo-mug-34-flown0
  path: flown/demo-mug-34-flown0.mcap
  label: mug
  instance: mug-34
  kind: free-flight
  split: train
  seed: 2721794472
  params:
    instance_index: 34
    instance_seed: 1178271492
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: fd88a974897b342807e65ad4f9578b6fdb1cc8014967bb2def5f94ebb4bc6732
- id: demo-mug-35-free0
  path: free/demo-mug-35-free0.mcap
  label: mug
  instance: mug-35
  kind: free-flight
  split: train
  seed: 1841134225
  params:
    instance_index: 35
    instance_seed: 401157331
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 480bcd1df114d301eded9aea6b2679d6b3c00b51f521a79726f85a558d52348e
- id: demo-mug-35-flown0
  path: flown/demo-mug-35-flown0.mcap
  label: mug
  instance: mug-35
  kind: free-flight
  split: train
  seed: 3881859305
  params:
    instance_index: 35
    instance_seed: 401157331
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e321a6a2774cf0380d0a38e59687c2dbfc11d314b5579c35fd45ce7b1762368e
- id: demo-mug-36-free0
  path: free/demo-mug-36-free0.mcap
  label: mug
  instance: mug-36
  kind: free-flight
  split: train
  seed: 941265586
  params:
    instance_index: 36
    instance_seed: 875827342
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 4b87fc4f03517de5f19e80f76a35f8db347a19bc7be3b3fac0c0f9256a4c8eb2
- id: demo-mug-36-flown0
  path: flown/demo-mug-36-flown0.mcap
  label: mug
  instance: mug-36
  kind: free-flight
  split: train
  seed: 1703789849
  params:
    instance_index: 36
    instance_seed: 875827342
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 10cd33e4fc1af2b5d765f004b899764d18b38fb7766bba1043fc2adc454091bd
- id: demo-mug-37-free0
  path: free/demo-mug-37-free0.mcap
  label: mug
  instance: mug-37
  kind: free-flight
  split: train
  seed: 543440625
  params:
    instance_index: 37
    instance_seed: 906868736
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: af28620087521e22eb9a9010f95e88179d09a760662737ce86adea787c0d04cd
- id: demo-mug-37-flown0
  path: flown/demo-mug-37-flown0.mcap
  label: mug
  instance: mug-37
  kind: free-flight
  split: train
  seed: 1388590145
  params:
    instance_index: 37
    instance_seed: 906868736
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 2a546d58626b0df8da0e48f9fdedc9eb6732cd8327abfd0f5d8716679ee8951b
- id: demo-mug-38-free0
  path: free/demo-mug-38-free0.mcap
  label: mug
  instance: mug-38
  kind: free-flight
  split: train
  seed: 3337784951
  params:
    instance_index: 38
    instance_seed: 2353561725
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 234ed07c58cbd01edd360be04257f356bc20521c1603fef36fe1ef9377cb47cd
- id: demo-mug-38-flown0
  path: flown/demo-mug-38-flown0.mcap
  label: mug
  instance: mug-38
  kind: free-flight
  split: train
  seed: 1043224322
  params:
    instance_index: 38
    instance_seed: 2353561725
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b88e430951fd3e7eb778553533d2395bb69923a225b3194aa7ed8f09b06505c5
- id: demo-mug-39-free0
  path: free/demo-mug-39-free0.mcap
  label: mug
  instance: mug-39
  kind: free-flight
  split: train
  seed: 2549311973
  params:
    instance_index: 39
    instance_seed: 3044167621
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 987102212fc53dbdccbfd3192f6a27ea8d09a36c7c88f0302d334ec682fcde1b
- id: demo-mug-39-flown0
  path: flown/demo-mug-39-flown0.mcap
  label: mug
  instance: mug-39
  kind: free-flight
  split: train
  seed: 2178067221
  params:
    instance_index: 39
    instance_seed: 3044167621
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [180.0, 100.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f6ecc6ab80ef9ff9da5ad5e2fce74fd82eddbbebffb0adade70675cd4f3d3bc1
- id: demo-mug-40-free0
  path: free/demo-mug-40-free0.mcap
  label: mug
  instance: mug-40
  kind: free-flight
  split: val
  seed: 916925295
  params:
    instance_index: 40
    instance_seed: 3940032920
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: e084e0da9cfd6fbd598774c8682eb7ad5b1dda351f633a74db70fd9a73a28b9e
- id: demo-mug-41-free0
  path: free/demo-mug-41-free0.mcap
  label: mug
  instance: mug-41
  kind: free-flight
  split: val
  seed: 807851324
  params:
    instance_index: 41
    instance_seed: 1436485601
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 14fd9b0321d95d8e619333394c18a04eedd15fff34ad5952afca83a4043d68c0
- id: demo-mug-42-free0
  path: free/demo-mug-42-free0.mcap
  label: mug
  instance: mug-42
  kind: free-flight
  split: val
  seed: 4180314621
  params:
    instance_index: 42
    instance_seed: 2937513412
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: f9f0fcd54b1158566cc9990b856c69d8045b4469fa3d6217599679a2707a8212
- id: demo-mug-43-free0
  path: free/demo-mug-43-free0.mcap
  label: mug
  instance: mug-43
  kind: free-flight
  split: test
  seed: 128775852
  params:
    instance_index: 43
    instance_seed: 3257842521
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 59cee230860f286501282877d448e8f1e68f97d6dd38ad791d67e1aa2d0b6ddf
- id: demo-mug-44-free0
  path: free/demo-mug-44-free0.mcap
  label: mug
  instance: mug-44
  kind: free-flight
  split: test
  seed: 3006317223
  params:
    instance_index: 44
    instance_seed: 2906431790
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: ac1f5122bb099f184d839a90497536fcaea9e7d1a66b7b7c6796b9fd41aa2458
- id: demo-mug-45-free0
  path: free/demo-mug-45-free0.mcap
  label: mug
  instance: mug-45
  kind: free-flight
  split: test
  seed: 2843537461
  params:
    instance_index: 45
    instance_seed: 2214718201
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: 8310bf1e042d61e98eeab3d1ca86455eedce28ded331f250f22cf965b6ee32a8
- id: demo-mug-46-free0
  path: free/demo-mug-46-free0.mcap
  label: mug
  instance: mug-46
  kind: free-flight
  split: test
  seed: 3683364599
  params:
    instance_index: 46
    instance_seed: 2878294100
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: b139576bb508d90c3a6ddc4019ae533a024d506ae0245e1a00bc399308ab8de0
- id: demo-mug-47-free0
  path: free/demo-mug-47-free0.mcap
  label: mug
  instance: mug-47
  kind: free-flight
  split: test
  seed: 2955727353
  params:
    instance_index: 47
    instance_seed: 566633320
    free:
      frames: 12
      frame_period_ns: 200000000
      hover_frames: 2
      target_size_px: [180.0, 300.0]
      offset_sigma_px: [60.0, 35.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 12
  sha256: a32fdef0d6aa2a3d9c05b6bb5b5eab47a91d3f368c62753df6272c9763231234
- id: demo-pen-40-grid0
  path: grid/demo-pen-40-grid0.mcap
  label: pen
  instance: pen-40
  kind: grid-scan
  split: val
  seed: 3693787869
  params:
    instance_index: 40
    instance_seed: 2321943934
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: e17b51aab35ac190da7ceb39adf14c12bc133cfdc7c5f197b4e2d9da9a228bda
- id: demo-pen-41-grid0
  path: grid/demo-pen-41-grid0.mcap
  label: pen
  instance: pen-41
  kind: grid-scan
  split: val
  seed: 3634480878
  params:
    instance_index: 41
    instance_seed: 101595736
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: b5657bba00c3bd9656e59745429e5ab5c250592bf0df78d40521e665668f0dca
- id: demo-pen-42-grid0
  path: grid/demo-pen-42-grid0.mcap
  label: pen
  instance: pen-42
  kind: grid-scan
  split: val
  seed: 343329554
  params:
    instance_index: 42
    instance_seed: 269190533
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: e7578cafd85afeed610a67bafe49a478309c8a8c6ed8e82a6aef2826ad661a8b
- id: demo-pen-43-grid0
  path: grid/demo-pen-43-grid0.mcap
  label: pen
  instance: pen-43
  kind: grid-scan
  split: test
  seed: 2150841127
  params:
    instance_index: 43
    instance_seed: 2167457239
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: f342bf07f83e43b9601e35780b0c6e619c3763560e8a14b4bdad67fcf8ca59ae
- id: demo-pen-44-grid0
  path: grid/demo-pen-44-grid0.mcap
  label: pen
  instance: pen-44
  kind: grid-scan
  split: test
  seed: 1033573167
  params:
    instance_index: 44
    instance_seed: 2654585977
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 850ef57c6525faeb4125133f533bfe066797f9661a2f14eed15400f5e2e5ecfc
- id: demo-pen-45-grid0
  path: grid/demo-pen-45-grid0.mcap
  label: pen
  instance: pen-45
  kind: grid-scan
  split: test
  seed: 1296224014
  params:
    instance_index: 45
    instance_seed: 2530600402
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 2f56a154c47466000941f3c4c695adf8c88a2b539ce9f38c8fe126b2376c2293
- id: demo-pen-46-grid0
  path: grid/demo-pen-46-grid0.mcap
  label: pen
  instance: pen-46
  kind: grid-scan
  split: test
  seed: 2769920832
  params:
    instance_index: 46
    instance_seed: 2858552126
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 7ff06799d6d74c7d16bea89364578ab5fd83a2ee51fa00a0814c68a736ddba74
- id: demo-pen-47-grid0
  path: grid/demo-pen-47-grid0.mcap
  label: pen
  instance: pen-47
  kind: grid-scan
  split: test
  seed: 742397548
  params:
    instance_index: 47
    instance_seed: 1730337255
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 6234d70365ae84ae8cb2e7f2f4fd786ff255211aeca968eb3e39b99f12db4774
- id: demo-box-40-grid0
  path: grid/demo-box-40-grid0.mcap
  label: box
  instance: box-40
  kind: grid-scan
  split: val
  seed: 1368796799
  params:
    instance_index: 40
    instance_seed: 1393523483
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 689d48aed060b7e49b28962738a575b236e95e5304d150d55d6f83fe4344cdd8
- id: demo-box-41-grid0
  path: grid/demo-box-41-grid0.mcap
  label: box
  instance: box-41
  kind: grid-scan
  split: val
  seed: 120847408
  params:
    instance_index: 41
    instance_seed: 3659499957
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 4333c32cf7ffef0e59871374b1d24338bf9c50047ebb8bb3a87e639d84e3c83a
- id: demo-box-42-grid0
  path: grid/demo-box-42-grid0.mcap
  label: box
  instance: box-42
  kind: grid-scan
  split: val
  seed: 3919750932
  params:
    instance_index: 42
    instance_seed: 3352027439
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 5bae8ea9f620904db47d0c1905677df72bbc8fc9a7ccdf10d307135f83c5add8
- id: demo-box-43-grid0
  path: grid/demo-box-43-grid0.mcap
  label: box
  instance: box-43
  kind: grid-scan
  split: test
  seed: 1878312513
  params:
    instance_index: 43
    instance_seed: 2652832585
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: de1f100497cc99414dde23f2e79cc9cf24bfd3a02aa587d58f2a9610e1d1c8d6
- id: demo-box-44-grid0
  path: grid/demo-box-44-grid0.mcap
  label: box
  instance: box-44
  kind: grid-scan
  split: test
  seed: 3459632222
  params:
    instance_index: 44
    instance_seed: 260563285
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: c3599fe2cd1db329051c6d8b51d6eba88e136361e9c7218017ba243dfe8aa3d4
- id: demo-box-45-grid0
  path: grid/demo-box-45-grid0.mcap
  label: box
  instance: box-45
  kind: grid-scan
  split: test
  seed: 1787075506
  params:
    instance_index: 45
    instance_seed: 3660625987
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: bd1d6953bb1cef9fa0dffbd6e048befd351d510ca2e2309d354079627664aa41
- id: demo-box-46-grid0
  path: grid/demo-box-46-grid0.mcap
  label: box
  instance: box-46
  kind: grid-scan
  split: test
  seed: 2760530637
  params:
    instance_index: 46
    instance_seed: 1246593101
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 622db7af6ff6ed2b011b278e0eea0c72764dc43b194e6693407698bfb008b46d
- id: demo-box-47-grid0
  path: grid/demo-box-47-grid0.mcap
  label: box
  instance: box-47
  kind: grid-scan
  split: test
  seed: 855580145
  params:
    instance_index: 47
    instance_seed: 4078194285
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 85d257e36dfe5ae53cf88dc627c2047207f7c16a3e4061bfc5a0d531080abd1b
- id: demo-circle-40-grid0
  path: grid/demo-circle-40-grid0.mcap
  label: circle
  instance: circle-40
  kind: grid-scan
  split: val
  seed: 84158208
  params:
    instance_index: 40
    instance_seed: 751238784
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 6bf145f0e8de08f8273fc7d1f63318760baec002053ada8648dfc6f485189c8b
- id: demo-circle-41-grid0
  path: grid/demo-circle-41-grid0.mcap
  label: circle
  instance: circle-41
  kind: grid-scan
  split: val
  seed: 1930500726
  params:
    instance_index: 41
    instance_seed: 145448507
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 34a15dc994712cf5d16a640d5334e43c5974ed61477c3ccbc8fa9895c5df7e67
- id: demo-circle-42-grid0
  path: grid/demo-circle-42-grid0.mcap
  label: circle
  instance: circle-42
  kind: grid-scan
  split: val
  seed: 4127200335
  params:
    instance_index: 42
    instance_seed: 3896973400
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 82e027f67995c465bb713972bf2df853d7a55496ab309976795e9f36a522c57f
- id: demo-circle-43-grid0
  path: grid/demo-circle-43-grid0.mcap
  label: circle
  instance: circle-43
  kind: grid-scan
  split: test
  seed: 3254584128
  params:
    instance_index: 43
    instance_seed: 4072990479
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 21c086ed9af50516c8e7aaae52b30cb38dfa7a4c931aae3f4e0f64eea11e69bb
- id: demo-circle-44-grid0
  path: grid/demo-circle-44-grid0.mcap
  label: circle
  instance: circle-44
  kind: grid-scan
  split: test
  seed: 3820167414
  params:
    instance_index: 44
    instance_seed: 1467129153
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 4fdb5f11a3f5211e8001827b46add95e8983c3aac2a9c3a7cef1967aacf98965
- id: demo-circle-45-grid0
  path: grid/demo-circle-45-grid0.mcap
  label: circle
  instance: circle-45
  kind: grid-scan
  split: test
  seed: 3237351119
  params:
    instance_index: 45
    instance_seed: 1286091339
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: bb3a3831bcf59d177de555094bdb575f8237a140f7bafc989788907ea2dcf93a
- id: demo-circle-46-grid0
  path: grid/demo-circle-46-grid0.mcap
  label: circle
  instance: circle-46
  kind: grid-scan
  split: test
  seed: 2049610780
  params:
    instance_index: 46
    instance_seed: 2648089133
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 3963c345dadd34b69a4792476b7835a1d7e05c482e444b1916d690972f145f64
- id: demo-circle-47-grid0
  path: grid/demo-circle-47-grid0.mcap
  label: circle
  instance: circle-47
  kind: grid-scan
  split: test
  seed: 1960583629
  params:
    instance_index: 47
    instance_seed: 4058835499
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 674b29acfc0b5fbf9441af6895def77cb5ee23d4299bea204164ffe0c6bd9e12
- id: demo-rectangle-40-grid0
  path: grid/demo-rectangle-40-grid0.mcap
  label: rectangle
  instance: rectangle-40
  kind: grid-scan
  split: val
  seed: 1764339191
  params:
    instance_index: 40
    instance_seed: 3922273928
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 19775268fba4b49dc99a523e6c462d999bebaf6f5ada990568785cafdcd2ff0f
- id: demo-rectangle-41-grid0
  path: grid/demo-rectangle-41-grid0.mcap
  label: rectangle
  instance: rectangle-41
  kind: grid-scan
  split: val
  seed: 2544708466
  params:
    instance_index: 41
    instance_seed: 3979796060
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 28bc96a033cf592c9f7c6fd1f2e0b607437b9d30718cf2883cdf66455501c4fa
- id: demo-rectangle-42-grid0
  path: grid/demo-rectangle-42-grid0.mcap
  label: rectangle
  instance: rectangle-42
  kind: grid-scan
  split: val
  seed: 1103596426
  params:
    instance_index: 42
    instance_seed: 3611926
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 72248e6600f85674ca896ff2337788d79fdc89089b13ddc20d57d50dfb1c84a6
- id: demo-rectangle-43-grid0
  path: grid/demo-rectangle-43-grid0.mcap
  label: rectangle
  instance: rectangle-43
  kind: grid-scan
  split: test
  seed: 2294046820
  params:
    instance_index: 43
    instance_seed: 2849651000
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: fb7ff360fb7461af933b8efc413cdba17b4131254b05d5dd88258485ea536d44
- id: demo-rectangle-44-grid0
  path: grid/demo-rectangle-44-grid0.mcap
  label: rectangle
  instance: rectangle-44
  kind: grid-scan
  split: test
  seed: 3710671148
  params:
    instance_index: 44
    instance_seed: 3269295806
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 9a3b7cfeb82594ff5f9b2619f3c691b9236c8797931b4ee5964d224d4ad0007e
- id: demo-rectangle-45-grid0
  path: grid/demo-rectangle-45-grid0.mcap
  label: rectangle
  instance: rectangle-45
  kind: grid-scan
  split: test
  seed: 310522042
  params:
    instance_index: 45
    instance_seed: 2492777636
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: e1dee480184fb10c22929273df36a5182a04a39bb866bca861690290d29efe59
- id: demo-rectangle-46-grid0
  path: grid/demo-rectangle-46-grid0.mcap
  label: rectangle
  instance: rectangle-46
  kind: grid-scan
  split: test
  seed: 429854045
  params:
    instance_index: 46
    instance_seed: 3138490391
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: aeef9cd60a5484d830daf5f7dc68a856509188acc3391f073a94ee7bbf1d21dd
- id: demo-rectangle-47-grid0
  path: grid/demo-rectangle-47-grid0.mcap
  label: rectangle
  instance: rectangle-47
  kind: grid-scan
  split: test
  seed: 3904993250
  params:
    instance_index: 47
    instance_seed: 1902321371
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 01a147ae25f9ebb5dfc26dbb4511c9d340a1053bd3036df626a57776a0dd8126
- id: demo-mug-40-grid0
  path: grid/demo-mug-40-grid0.mcap
  label: mug
  instance: mug-40
  kind: grid-scan
  split: val
  seed: 72923770
  params:
    instance_index: 40
    instance_seed: 3940032920
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 9cd6f10e512e555f8e51c1563d37be1db0ea70fe66e1e06b74f5b5a026b9509b
- id: demo-mug-41-grid0
  path: grid/demo-mug-41-grid0.mcap
  label: mug
  instance: mug-41
  kind: grid-scan
  split: val
  seed: 1622697246
  params:
    instance_index: 41
    instance_seed: 1436485601
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 0e3eecf8fc0892421e77650b0a3dafdfa3f7c1cf2ceccb96ed50374edf8d7f83
- id: demo-mug-42-grid0
  path: grid/demo-mug-42-grid0.mcap
  label: mug
  instance: mug-42
  kind: grid-scan
  split: val
  seed: 1635479348
  params:
    instance_index: 42
    instance_seed: 2937513412
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 0b8214391ae8f58d4fe922fd45de9d21e9b32a52db8f5d68f9704fc9033e59f9
- id: demo-mug-43-grid0
  path: grid/demo-mug-43-grid0.mcap
  label: mug
  instance: mug-43
  kind: grid-scan
  split: test
  seed: 2965578023
  params:
    instance_index: 43
    instance_seed: 3257842521
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 9014d79674130ab930b9d4b6cb00c391e459b8a80ddc56b0dfb8b74663715c3b
- id: demo-mug-44-grid0
  path: grid/demo-mug-44-grid0.mcap
  label: mug
  instance: mug-44
  kind: grid-scan
  split: test
  seed: 2118831625
  params:
    instance_index: 44
    instance_seed: 2906431790
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 528916b9b5e5d79ca0ee3829a7862feb619ce8f4c72e8ff2e91cfce10d4ea7f1
- id: demo-mug-45-grid0
  path: grid/demo-mug-45-grid0.mcap
  label: mug
  instance: mug-45
  kind: grid-scan
  split: test
  seed: 3903965440
  params:
    instance_index: 45
    instance_seed: 2214718201
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 490fead385489851f3ee47aaaaad98df3f37b90b5e3dadac38cdb09ad31f02c2
- id: demo-mug-46-grid0
  path: grid/demo-mug-46-grid0.mcap
  label: mug
  instance: mug-46
  kind: grid-scan
  split: test
  seed: 3520150385
  params:
    instance_index: 46
    instance_seed: 2878294100
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 7e981402c960424e9d569dfe5ec437791dd42d1c2d8421801f1cf3268ede0835
- id: demo-mug-47-grid0
  path: grid/demo-mug-47-grid0.mcap
  label: mug
  instance: mug-47
  kind: grid-scan
  split: test
  seed: 3517204870
  params:
    instance_index: 47
    instance_seed: 566633320
    grid:
      step_px: 10.0
      step_multiple: 6
      extent_px: [360.0, 200.0]
      target_size_px: 250.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 91
  sha256: 0f7fcf09e43925a0bf593177c7374b939dce1ce8fce1451c8348565a64a4b6dc
