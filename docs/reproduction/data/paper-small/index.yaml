# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.52
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.55
  summary: point-0001.summary.yaml
  data: point-0001.json
- name: point-0002
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.58
  summary: point-0002.summary.yaml
  data: point-0002.json
- name: point-0003
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.6
  summary: point-0003.summary.yaml
  data: point-0003.json
- name: point-0004
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.62
  summary: point-0004.summary.yaml
  data: point-0004.json
- name: point-0005
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.63
  summary: point-0005.summary.yaml
  data: point-0005.json
- name: point-0006
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
  summary: point-0006.summary.yaml
  data: point-0006.json
- name: point-0007
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.64
  summary: point-0007.summary.yaml
  data: point-0007.json
- name: point-0008
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.643
  summary: point-0008.summary.yaml
  data: point-0008.json
- name: point-0009
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.5
  summary: point-0009.summary.yaml
  data: point-0009.json
- name: point-0010
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.54
  summary: point-0010.summary.yaml
  data: point-0010.json
- name: point-0011
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.57
  summary: point-0011.summary.yaml
  data: point-0011.json
- name: point-0012
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.59
  summary: point-0012.summary.yaml
  data: point-0012.json
- name: point-0013
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.6
  summary: point-0013.summary.yaml
  data: point-0013.json
- name: point-0014
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.61
  summary: point-0014.summary.yaml
  data: point-0014.json
- name: point-0015
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.615
  summary: point-0015.summary.yaml
  data: point-0015.json
- name: point-0016
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.62
  summary: point-0016.summary.yaml
  data: point-0016.json
- name: point-0017
  status: complete
  set:
    forces.contact.friction: 0.1
    volume_fraction: 0.6175
  summary: point-0017.summary.yaml
  data: point-0017.json
- name: point-0018
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.5
  summary: point-0018.summary.yaml
  data: point-0018.json
- name: point-0019
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.53
  summary: point-0019.summary.yaml
  data: point-0019.json
- name: point-0020
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.56
  summary: point-0020.summary.yaml
  data: point-0020.json
- name: point-0021
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.58
  summary: point-0021.summary.yaml
  data: point-0021.json
- name: point-0022
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.59
  summary: point-0022.summary.yaml
  data: point-0022.json
- name: point-0023
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.6
  summary: point-0023.summary.yaml
  data: point-0023.json
- name: point-0024
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.605
  summary: point-0024.summary.yaml
  data: point-0024.json
- name: point-0025
  status: complete
  set:
    forces.contact.friction: 0.2
    volume_fraction: 0.61
  summary: point-0025.summary.yaml
  data: point-0025.json
- name: point-0026
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.48
  summary: point-0026.summary.yaml
  data: point-0026.json
- name: point-0027
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.51
  summary: point-0027.summary.yaml
  data: point-0027.json
- name: point-0028
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
  summary: point-0028.summary.yaml
  data: point-0028.json
- name: point-0029
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
  summary: point-0029.summary.yaml
  data: point-0029.json
- name: point-0030
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.57
  summary: point-0030.summary.yaml
  data: point-0030.json
- name: point-0031
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.575
  summary: point-0031.summary.yaml
  data: point-0031.json
- name: point-0032
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.58
  summary: point-0032.summary.yaml
  data: point-0032.json
- name: point-0033
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.585
  summary: point-0033.summary.yaml
  data: point-0033.json
- name: point-0034
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.47
  summary: point-0034.summary.yaml
  data: point-0034.json
- name: point-0035
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.5
  summary: point-0035.summary.yaml
  data: point-0035.json
- name: point-0036
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.53
  summary: point-0036.summary.yaml
  data: point-0036.json
- name: point-0037
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.55
  summary: point-0037.summary.yaml
  data: point-0037.json
- name: point-0038
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.56
  summary: point-0038.summary.yaml
  data: point-0038.json
- name: point-0039
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.565
  summary: point-0039.summary.yaml
  data: point-0039.json
- name: point-0040
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.57
  summary: point-0040.summary.yaml
  data: point-0040.json
- name: point-0041
  status: complete
  set:
    forces.contact.friction: 1.0
    volume_fraction: 0.575
  summary: point-0041.summary.yaml
  data: point-0041.json
- name: point-0042
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.46
  summary: point-0042.summary.yaml
  data: point-0042.json
- name: point-0043
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.49
  summary: point-0043.summary.yaml
  data: point-0043.json
- name: point-0044
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.52
  summary: point-0044.summary.yaml
  data: point-0044.json
- name: point-0045
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.53
  summary: point-0045.summary.yaml
  data: point-0045.json
- name: point-0046
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.54
  summary: point-0046.summary.yaml
  data: point-0046.json
- name: point-0047
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.545
  summary: point-0047.summary.yaml
  data: point-0047.json
- name: point-0048
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.55
  summary: point-0048.summary.yaml
  data: point-0048.json
- name: point-0049
  status: complete
  set:
    forces.contact.friction: 10.0
    volume_fraction: 0.555
  summary: point-0049.summary.yaml
  data: point-0049.json
- name: point-0050
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 1.0
  summary: point-0050.summary.yaml
  data: point-0050.json
- name: point-0051
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 3.0
  summary: point-0051.summary.yaml
  data: point-0051.json
- name: point-0052
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 10.0
  summary: point-0052.summary.yaml
  data: point-0052.json
- name: point-0053
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 30.0
  summary: point-0053.summary.yaml
  data: point-0053.json
- name: point-0054
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 100.0
  summary: point-0054.summary.yaml
  data: point-0054.json
- name: point-0055
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 300.0
  summary: point-0055.summary.yaml
  data: point-0055.json
- name: point-0056
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 1000.0
  summary: point-0056.summary.yaml
  data: point-0056.json
- name: point-0057
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 3000.0
  summary: point-0057.summary.yaml
  data: point-0057.json
- name: point-0058
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 3.0
  summary: point-0058.summary.yaml
  data: point-0058.json
- name: point-0059
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 30.0
  summary: point-0059.summary.yaml
  data: point-0059.json
- name: point-0060
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 300.0
  summary: point-0060.summary.yaml
  data: point-0060.json
- name: point-0061
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 3000.0
  summary: point-0061.summary.yaml
  data: point-0061.json
- name: point-0062
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 3.0
  summary: point-0062.summary.yaml
  data: point-0062.json
- name: point-0063
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 30.0
  summary: point-0063.summary.yaml
  data: point-0063.json
- name: point-0064
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 300.0
  summary: point-0064.summary.yaml
  data: point-0064.json
- name: point-0065
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 3000.0
  summary: point-0065.summary.yaml
  data: point-0065.json
- name: point-0066
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 60.0
  summary: point-0066.summary.yaml
  data: point-0066.json
- name: point-0067
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 150.0
  summary: point-0067.summary.yaml
  data: point-0067.json
- name: point-0068
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.54
    forces.contact.critical_load: 200.0
  summary: point-0068.summary.yaml
  data: point-0068.json
- name: point-0069
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 100.0
  summary: point-0069.summary.yaml
  data: point-0069.json
- name: point-0070
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 150.0
  summary: point-0070.summary.yaml
  data: point-0070.json
- name: point-0071
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.52
    forces.contact.critical_load: 200.0
  summary: point-0071.summary.yaml
  data: point-0071.json
- name: point-0072
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 100.0
  summary: point-0072.summary.yaml
  data: point-0072.json
- name: point-0073
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 150.0
  summary: point-0073.summary.yaml
  data: point-0073.json
- name: point-0074
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.56
    forces.contact.critical_load: 200.0
  summary: point-0074.summary.yaml
  data: point-0074.json
- name: point-0075
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.638
  summary: point-0075.summary.yaml
  data: point-0075.json
- name: point-0076
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.49
  summary: point-0076.summary.yaml
  data: point-0076.json
- name: point-0077
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.46
  summary: point-0077.summary.yaml
  data: point-0077.json
