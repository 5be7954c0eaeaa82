<?xml version="1.0" encoding="UTF-8"?>
<oem id="CCSDS_OEM_VERS" version="3.0">
  <header>
    <CREATION_DATE>2026-12-16T00:00:00.000</CREATION_DATE>
    <ORIGINATOR>dyncomp make_ccsds_samples.py (Orekit)</ORIGINATOR>
  </header>

  <body>

    <metadata>
      <OBJECT_NAME>RUN_2</OBJECT_NAME>
      <OBJECT_ID>RUN_2</OBJECT_ID>
      <CENTER_NAME>EARTH</CENTER_NAME>
      <REF_FRAME>GCRF</REF_FRAME>
      <TIME_SYSTEM>TAI</TIME_SYSTEM>
      <START_TIME>2007-11-20T00:00:32.000</START_TIME>
      <STOP_TIME>2007-11-20T08:00:32.000</STOP_TIME>
      <INTERPOLATION>LAGRANGE</INTERPOLATION>
      <INTERPOLATION_DEGREE>7</INTERPOLATION_DEGREE>
    </metadata>

    <data>
      <stateVector>
        <EPOCH>2007-11-20T00:00:32.000</EPOCH>
        <X units="km">-4292.65341</X>
        <Y units="km">955.16847</Y>
        <Z units="km">5139.356569999999</Z>
        <X_DOT units="km/s">0.10964966300000004</X_DOT>
        <Y_DOT units="km/s">-7.527726490000001</Y_DOT>
        <Z_DOT units="km/s">1.484521489000001</Z_DOT>
        <X_DDOT units="km/s**2">0.005528986645647704</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0012302679043854484</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006619549991284245</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:01:32.000</EPOCH>
        <X units="km">-4276.130763468806</X>
        <Y units="km">501.6401506129777</Y>
        <Z units="km">5216.447947544339</Z>
        <X_DOT units="km/s">0.44089950900368097</X_DOT>
        <Y_DOT units="km/s">-7.5840430463815665</Y_DOT>
        <Z_DOT units="km/s">1.0841893911904288</Z_DOT>
        <X_DDOT units="km/s**2">0.0055084167672915215</X_DDOT>
        <Y_DDOT units="km/s**2">-6.462017112268153E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006719712499307971</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:02:32.000</EPOCH>
        <X units="km">-4239.785464301085</X>
        <Y units="km">45.78644918269716</Y>
        <Z units="km">5269.35767943437</Z>
        <X_DOT units="km/s">0.7701498655303245</X_DOT>
        <Y_DOT units="km/s">-7.605207759963551</Y_DOT>
        <Z_DOT units="km/s">0.6787772315121873</Z_DOT>
        <X_DDOT units="km/s**2">0.005462360295175098</X_DDOT>
        <Y_DDOT units="km/s**2">-5.8989324855814565E-5</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00678881759739301</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:03:32.000</EPOCH>
        <X units="km">-4183.783256403172</X>
        <Y units="km">-410.27948093330826</Y>
        <Z units="km">5297.837088057253</Z>
        <X_DOT units="km/s">1.0958768942238764</X_DOT>
        <Y_DOT units="km/s">-7.591112908171314</Y_DOT>
        <Z_DOT units="km/s">0.2701592373403533</Z_DOT>
        <X_DDOT units="km/s**2">0.005391015175659347</X_DDOT>
        <Y_DDOT units="km/s**2">5.286657487784452E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0068265295761141855</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:04:32.000</EPOCH>
        <X units="km">-4108.380888058775</X>
        <Y units="km">-864.4428942531422</Y>
        <Z units="km">5301.750468090165</Z>
        <X_DOT units="km/s">1.4165721124678534</X_DOT>
        <Y_DOT units="km/s">-7.541813194399916</Y_DOT>
        <Z_DOT units="km/s">-0.13977450681788728</Z_DOT>
        <X_DDOT units="km/s**2">0.005294695173970176</X_DDOT>
        <Y_DDOT units="km/s**2">0.0011140548418181243</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006832655827647674</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:05:32.000</EPOCH>
        <X units="km">-4013.924982713791</X>
        <Y units="km">-1314.5972007193368</Y>
        <Z units="km">5281.075779524175</Z>
        <X_DOT units="km/s">1.7307493110910444</X_DOT>
        <Y_DOT units="km/s">-7.457525692534677</Y_DOT>
        <Z_DOT units="km/s">-0.5491266849310631</Z_DOT>
        <X_DDOT units="km/s**2">0.005173828742063084</X_DDOT>
        <Y_DDOT units="km/s**2">0.0016944763070083396</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006807148059514109</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:06:32.000</EPOCH>
        <X units="km">-3900.8504970411936</X>
        <Y units="km">-1758.6536879640307</Y>
        <Z units="km">5235.904821340471</Z>
        <X_DOT units="km/s">2.0369513889168003</X_DOT>
        <Y_DOT units="km/s">-7.338629059327885</Y_DOT>
        <Z_DOT units="km/s">-0.9560014291710999</Z_DOT>
        <X_DDOT units="km/s**2">0.005028957378922205</X_DDOT>
        <Y_DDOT units="km/s**2">0.0022672477316841052</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006750102883098636</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:07:32.000</EPOCH>
        <X units="km">-3769.6787721885526</X>
        <Y units="km">-2194.551174335262</Y>
        <Z units="km">5166.442883723078</Z>
        <X_DOT units="km/s">2.3337570737290387</X_DOT>
        <Y_DOT units="km/s">-7.185662014249195</Y_DOT>
        <Z_DOT units="km/s">-1.3585130159568326</Z_DOT>
        <X_DDOT units="km/s**2">0.004860733484518535</X_DDOT>
        <Y_DDOT units="km/s**2">0.0028297181328232634</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006661761767617577</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:08:32.000</EPOCH>
        <X units="km">-3621.015185932964</X>
        <Y units="km">-2620.265548797706</Y>
        <Z units="km">5073.007878975914</Z>
        <X_DOT units="km/s">2.6197874993606947</X_DOT>
        <Y_DOT units="km/s">-6.999321089487857</Y_DOT>
        <Z_DOT units="km/s">-1.7547945400153804</Z_DOT>
        <X_DDOT units="km/s**2">0.004669917710639589</X_DDOT>
        <Y_DDOT units="km/s**2">0.0033792800815764653</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006542510352422029</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:09:32.000</EPOCH>
        <X units="km">-3455.5464152788327</X>
        <Y units="km">-3033.819154075309</Y>
        <Z units="km">4956.028953621322</Z>
        <X_DOT units="km/s">2.8937126088653264</X_DOT>
        <Y_DOT units="km/s">-6.78045765591218</Y_DOT>
        <Z_DOT units="km/s">-2.143006527807453</Z_DOT>
        <X_DDOT units="km/s**2">0.004457375813896035</X_DDOT>
        <Y_DDOT units="km/s**2">0.00391338170464674</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00639287711291171</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:10:32.000</EPOCH>
        <X units="km">-3274.0373208254096</X>
        <Y units="km">-3433.289969846931</Y>
        <Z units="km">4816.0445864834355</Z>
        <X_DOT units="km/s">3.1542573541163184</X_DOT>
        <Y_DOT units="km/s">-6.530074233976248</Y_DOT>
        <Z_DOT units="km/s">-2.5213454514546747</Z_DOT>
        <X_DDOT units="km/s**2">0.004224075018406258</X_DDOT>
        <Y_DDOT units="km/s**2">0.0044295385090231685</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0062135313778789395</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:11:32.000</EPOCH>
        <X units="km">-3077.327465995503</X>
        <Y units="km">-3816.8205534421886</Y>
        <Z units="km">4653.700179893785</Z>
        <X_DOT units="km/s">3.400207662696395</X_DOT>
        <Y_DOT units="km/s">-6.249320101794781</Y_DOT>
        <Z_DOT units="km/s">-2.888052104256609</Z_DOT>
        <X_DDOT units="km/s**2">0.003971079897949361</X_DDOT>
        <Y_DDOT units="km/s**2">0.004925344975904616</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006005280698809629</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:12:32.000</EPOCH>
        <X units="km">-2866.3272859459603</X>
        <Y units="km">-4182.626696315754</Y>
        <Z units="km">4469.745153488649</Z>
        <X_DOT units="km/s">3.630416143598425</X_DOT>
        <Y_DOT units="km/s">-5.939486215871239</Y_DOT>
        <Z_DOT units="km/s">-3.241419799001876</Z_DOT>
        <X_DDOT units="km/s**2">0.0036995477897517875</X_DDOT>
        <Y_DDOT units="km/s**2">0.005398485869210506</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005769067574530445</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:13:32.000</EPOCH>
        <X units="km">-2642.013922665895</X>
        <Y units="km">-4529.005755605945</Y>
        <Z units="km">4265.029552387508</Z>
        <X_DOT units="km/s">3.843807504061538</X_DOT>
        <Y_DOT units="km/s">-5.6019994632472425</Y_DOT>
        <Z_DOT units="km/s">-3.57980235057069</Z_DOT>
        <X_DDOT units="km/s**2">0.0034107237545193117</X_DDOT>
        <Y_DDOT units="km/s**2">0.005846747203895528</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005505965537598916</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:14:32.000</EPOCH>
        <X units="km">-2405.4267444014254</X>
        <Y units="km">-4854.344621308027</Y>
        <Z units="km">4040.500183838725</Z>
        <X_DOT units="km/s">4.039383650818055</X_DOT>
        <Y_DOT units="km/s">-5.238416267126639</Y_DOT>
        <Z_DOT units="km/s">-3.901621804803471</Z_DOT>
        <X_DDOT units="km/s**2">0.003105935099830076</X_DDOT>
        <Y_DDOT units="km/s**2">0.006268026819392422</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005217174611974075</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:15:32.000</EPOCH>
        <X units="km">-2157.6625691168033</X>
        <Y units="km">-5157.127281014168</Y>
        <Z units="km">3797.196298681009</Z>
        <X_DOT units="km/s">4.216228450129917</X_DOT>
        <Y_DOT units="km/s">-4.850415571297094</Y_DOT>
        <Z_DOT units="km/s">-4.2053758762796685</Z_DOT>
        <X_DDOT units="km/s**2">0.002786585486546945</X_DDOT>
        <Y_DDOT units="km/s**2">0.006660344503928519</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00490401615476209</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:16:32.000</EPOCH>
        <X units="km">-1899.8706132021823</X>
        <Y units="km">-5435.941945788514</Y>
        <Z units="km">3536.2448361855404</Z>
        <X_DOT units="km/s">4.373512122249503</X_DOT>
        <Y_DOT units="km/s">-4.4397912319063</Y_DOT>
        <Z_DOT units="km/s">-4.489645058518769</Z_DOT>
        <X_DDOT units="km/s**2">0.00245414864046931</X_DDOT>
        <Y_DDOT units="km/s**2">0.007021851616222289</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004567927098184874</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:17:32.000</EPOCH>
        <X units="km">-1633.2471880586513</X>
        <Y units="km">-5689.487702555039</Y>
        <Z units="km">3258.8552530017887</Z>
        <X_DOT units="km/s">4.5104952473498505</X_DOT>
        <Y_DOT units="km/s">-4.008443848327682</Y_DOT>
        <Z_DOT units="km/s">-4.753099371186807</Z_DOT>
        <X_DDOT units="km/s**2">0.002110161694002277</X_DDOT>
        <Y_DDOT units="km/s**2">0.007350840152187377</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004210453611346137</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:18:32.000</EPOCH>
        <X units="km">-1359.0301685223212</X>
        <Y units="km">-5916.580660373258</Y>
        <Z units="km">2966.313959017746</Z>
        <X_DOT units="km/s">4.626532361531983</X_DOT>
        <Y_DOT units="km/s">-3.5583720679498168</Y_DOT>
        <Z_DOT units="km/s">-4.994504710170243</Z_DOT>
        <X_DDOT units="km/s**2">0.0017562181851510225</X_DDOT>
        <Y_DDOT units="km/s**2">0.007645751205772221</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0038332442048424832</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:19:32.000</EPOCH>
        <X units="km">-1078.4932583221623</X>
        <Y units="km">-6116.159560157523</Y>
        <Z units="km">2659.978384950043</Z>
        <X_DOT units="km/s">4.721075123230147</X_DOT>
        <Y_DOT units="km/s">-3.0916634027212204</Y_DOT>
        <Z_DOT units="km/s">-5.212728767866568</Z_DOT>
        <X_DDOT units="km/s**2">0.0013939607436233039</X_DDOT>
        <Y_DDOT units="km/s**2">0.007905182774957326</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003438042304757059</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:20:32.000</EPOCH>
        <X units="km">-792.9400788919526</X>
        <Y units="km">-6287.2908197522775</Y>
        <Z units="km">2341.2707083885207</Z>
        <X_DOT units="km/s">4.793675032195056</X_DOT>
        <Y_DOT units="km/s">-2.6104845981539597</Y_DOT>
        <Z_DOT units="km/s">-5.406746492737697</Z_DOT>
        <X_DDOT units="km/s**2">0.0010250734962166204</X_DDOT>
        <Y_DDOT units="km/s**2">0.008127896866230075</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0030266783260484045</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:21:32.000</EPOCH>
        <X units="km">-503.6981088666243</X>
        <Y units="km">-6429.17298880041</Y>
        <Z units="km">2011.6712668210816</Z>
        <X_DOT units="km/s">4.84398568523487</X_DOT>
        <Y_DOT units="km/s">-2.117071598211239</Y_DOT>
        <Z_DOT units="km/s">-5.5756450590760585</Z_DOT>
        <X_DDOT units="km/s**2">6.512742259496062E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.00831282585356268</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0026010612787726035</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:22:32.000</EPOCH>
        <X units="km">-212.11250247912105</X>
        <Y units="km">-6541.140590524595</Y>
        <Z units="km">1672.7116878453203</Z>
        <X_DOT units="km/s">4.871764555026383</X_DOT>
        <Y_DOT units="km/s">-1.6137191520511143</Y_DOT>
        <Z_DOT units="km/s">-5.718628320040297</Z_DOT>
        <X_DDOT units="km/s**2">2.74306321541223E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008459078051032852</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002163169943917025</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:23:32.000</EPOCH>
        <X units="km">80.46018417189318</X>
        <Y units="km">-6622.667330371436</Y>
        <Z units="km">1325.9677683219988</Z>
        <X_DOT units="km/s">4.876874280565246</X_DOT>
        <Y_DOT units="km/s">-1.1027701109467758</Y_DOT>
        <Z_DOT units="km/s">-5.8350207193214345</Z_DOT>
        <X_DDOT units="km/s**2">-1.0406944418253966E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.00856594246174222</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0017150436588416035</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:24:32.000</EPOCH>
        <X units="km">372.6583293978988</X>
        <Y units="km">-6673.36865443234</Y>
        <Z units="km">973.0521356297982</Z>
        <X_DOT units="km/s">4.859283460193275</X_DOT>
        <Y_DOT units="km/s">-0.5866044658290881</Y_DOT>
        <Z_DOT units="km/s">-5.924270639292712</Z_DOT>
        <X_DDOT units="km/s**2">-4.8208326659505995E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008632892669592806</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.001258772755380568</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:25:32.000</EPOCH>
        <X units="km">663.1216146841903</X>
        <Y units="km">-6693.003643639448</Y>
        <Z units="km">615.6067254304452</Z>
        <X_DOT units="km/s">4.819066940610407</X_DOT>
        <Y_DOT units="km/s">-0.0676281777771717</Y_DOT>
        <Z_DOT units="km/s">-5.985953166166365</Z_DOT>
        <X_DDOT units="km/s**2">-8.579647503727905E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008659589844758836</Y_DDOT>
        <Z_DDOT units="km/s**2">-7.964886965165232E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:26:32.000</EPOCH>
        <X units="km">950.4973955663725</X>
        <Y units="km">-6681.476232924327</Y>
        <Z units="km">255.29511143760627</Z>
        <X_DOT units="km/s">4.756405597834193</X_DOT>
        <Y_DOT units="km/s">0.4517381446046795</Y_DOT>
        <Z_DOT units="km/s">-6.019772255515229</Z_DOT>
        <X_DDOT units="km/s**2">-0.001229951396173605</X_DDOT>
        <Y_DDOT units="km/s**2">0.008645884838315883</Y_DDOT>
        <Z_DDOT units="km/s**2">-3.303539601619598E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:27:32.000</EPOCH>
        <X units="km">1233.4470440809205</X>
        <Y units="km">-6638.835747804629</Y>
        <Z units="km">-106.20527640733789</Z>
        <X_DOT units="km/s">4.671585608695668</X_DOT>
        <Y_DOT units="km/s">0.9690706656598396</Y_DOT>
        <Z_DOT units="km/s">-6.025562284501238</Z_DOT>
        <X_DDOT units="km/s**2">-0.0015962970886331128</X_DDOT>
        <Y_DDOT units="km/s**2">0.008591819346432118</Y_DDOT>
        <Z_DDOT units="km/s**2">1.3744827906481737E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:28:32.000</EPOCH>
        <X units="km">1510.6522322465146</X>
        <Y units="km">-6565.276754211935</Y>
        <Z units="km">-467.2110082229098</Z>
        <X_DOT units="km/s">4.564997214139449</X_DOT>
        <Y_DOT units="km/s">1.4819537847178164</Y_DOT>
        <Z_DOT units="km/s">-6.003288980269044</Z_DOT>
        <X_DDOT units="km/s**2">-0.0019552805406825163</X_DDOT>
        <Y_DDOT units="km/s**2">0.0084976261297518</Y_DDOT>
        <Z_DDOT units="km/s**2">6.047246171359984E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:29:32.000</EPOCH>
        <X units="km">1780.821126190235</X>
        <Y units="km">-6461.138220773682</Y>
        <Z units="km">-826.0405472726728</Z>
        <X_DOT units="km/s">4.437132978310138</X_DOT>
        <Y_DOT units="km/s">1.987991582714935</Y_DOT>
        <Z_DOT units="km/s">-5.953049717192046</Z_DOT>
        <X_DDOT units="km/s**2">-0.0023052136487643274</X_DDOT>
        <Y_DDOT units="km/s**2">0.008363728279068765</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0010692819823400416</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:30:32.000</EPOCH>
        <X units="km">2042.694460853518</X>
        <Y units="km">-6326.901996193725</Y>
        <Z units="km">-1181.0221418424937</Z>
        <X_DOT units="km/s">4.28858555013723</X_DOT>
        <Y_DOT units="km/s">2.484819196048761</Y_DOT>
        <Z_DOT units="km/s">-5.87507317897892</Z_DOT>
        <X_DDOT units="km/s**2">-0.002644449713422291</X_DDOT>
        <Y_DDOT units="km/s**2">0.008190737524051675</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0015289382354499491</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:31:32.000</EPOCH>
        <X units="km">2295.0514656973182</X>
        <Y units="km">-6163.1906078193615</Y>
        <Z units="km">-1530.501677766388</Z>
        <X_DOT units="km/s">4.120044936856675</X_DOT>
        <Y_DOT units="km/s">2.970114060297215</Y_DOT>
        <Z_DOT units="km/s">-5.769718385038564</Z_DOT>
        <X_DDOT units="km/s**2">-0.0029713914799803357</X_DDOT>
        <Y_DDOT units="km/s**2">0.00797945158759438</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001981532751392525</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:32:32.000</EPOCH>
        <X units="km">2536.71561247347</X>
        <Y units="km">-5970.76439091658</Y>
        <Z units="km">-1872.8504535242212</Z>
        <X_DOT units="km/s">3.9322953016085496</X_DOT>
        <Y_DOT units="km/s">3.441606966764593</Y_DOT>
        <Z_DOT units="km/s">-5.637473083936311</Z_DOT>
        <X_DDOT units="km/s**2">-0.0032844989546095033</X_DDOT>
        <Y_DDOT units="km/s**2">0.007730850594270253</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00242493692493272</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:33:32.000</EPOCH>
        <X units="km">2766.5601569375253</X>
        <Y units="km">-5750.517961578819</Y>
        <Z units="km">-2206.4728401080624</Z>
        <X_DOT units="km/s">3.726211299906197</X_DOT>
        <Y_DOT units="km/s">3.897092875503677</Y_DOT>
        <Z_DOT units="km/s">-5.47895152022915</Z_DOT>
        <X_DDOT units="km/s**2">-0.003582296952014191</X_DDOT>
        <Y_DDOT units="km/s**2">0.007446092547313388</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00285706454276812</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:34:32.000</EPOCH>
        <X units="km">2983.5134473441585</X>
        <Y units="km">-5503.476049545951</Y>
        <Z units="km">-2529.8137883348595</Z>
        <X_DOT units="km/s">3.502753972361574</X_DOT>
        <Y_DOT units="km/s">4.334441429506491</Y_DOT>
        <Z_DOT units="km/s">-5.2948915844166455</Z_DOT>
        <X_DDOT units="km/s**2">-0.003863382332248356</X_DDOT>
        <Y_DDOT units="km/s**2">0.007126507894474108</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0032758819647457607</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:35:32.000</EPOCH>
        <X units="km">3186.563973684866</X>
        <Y units="km">-5230.788710488591</Y>
        <Z units="km">-2841.3661469700155</Z>
        <X_DOT units="km/s">3.2629662135540385</X_DOT>
        <Y_DOT units="km/s">4.751607116153048</Y_DOT>
        <Z_DOT units="km/s">-5.086151359161027</Z_DOT>
        <X_DDOT units="km/s**2">-0.0041264308857924025</X_DDOT>
        <Y_DDOT units="km/s**2">0.0067735932089430335</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0036794180576716503</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:36:32.000</EPOCH>
        <X units="km">3374.765132893362</X>
        <Y units="km">-4933.725940496797</Y>
        <Z units="km">-3139.677755916762</Z>
        <X_DOT units="km/s">3.00796783932507</X_DOT>
        <Y_DOT units="km/s">5.146639023751209</Y_DOT>
        <Z_DOT units="km/s">-4.8537050782878834</Z_DOT>
        <X_DDOT units="km/s**2">-0.004370203827971644</X_DDOT>
        <Y_DDOT units="km/s**2">0.006389004017247388</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0040657738263821346</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:37:32.000</EPOCH>
        <X units="km">3547.2396866497616</X>
        <Y units="km">-4613.671718581531</Y>
        <Z units="km">-3423.3582798155803</Z>
        <X_DOT units="km/s">2.73895027705011</X_DOT>
        <Y_DOT units="km/s">5.517690143081521</Y_DOT>
        <Z_DOT units="km/s">-4.598638518351906</Z_DOT>
        <X_DDOT units="km/s**2">-0.004593553866062812</X_DDOT>
        <Y_DDOT units="km/s**2">0.00597454681153813</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0044331316883796604</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:38:32.000</EPOCH>
        <X units="km">3703.1838899522045</X>
        <Y units="km">-4272.117505931821</Y>
        <Z units="km">-3691.085748680485</Z>
        <X_DOT units="km/s">2.4571709055625184</X_DOT>
        <Y_DOT units="km/s">5.863026166265365</Y_DOT>
        <Z_DOT units="km/s">-4.3221438457143915</Z_DOT>
        <X_DDOT units="km/s**2">-0.0047954308049967115</X_DDOT>
        <Y_DDOT units="km/s**2">0.0055321702889498114</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004779764340391748</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:39:32.000</EPOCH>
        <X units="km">3841.8712702847697</X>
        <Y units="km">-3910.655233451636</Y>
        <Z units="km">-3941.6127736673216</Z>
        <X_DOT units="km/s">2.163947073366407</X_DOT>
        <Y_DOT units="km/s">6.1810337379860325</Y_DOT>
        <Z_DOT units="km/s">-4.025513945105758</Z_DOT>
        <X_DDOT units="km/s**2">-0.004974886660399813</X_DDOT>
        <Y_DDOT units="km/s**2">0.005063955865673553</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005104043167673755</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:40:32.000</EPOCH>
        <X units="km">3962.656038983185</X>
        <Y units="km">-3530.969811710147</Y>
        <Z units="km">-4173.772407714485</Z>
        <X_DOT units="km/s">1.8606498255592732</X_DOT>
        <Y_DOT units="km/s">6.470228117090776</Y_DOT>
        <Z_DOT units="km/s">-3.7101362585136335</Z_DOT>
        <X_DDOT units="km/s**2">-0.005131080250798582</X_DDOT>
        <Y_DDOT units="km/s**2">0.00457210751798708</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005404446149721125</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:41:32.000</EPOCH>
        <X units="km">4064.976118273865</X>
        <Y units="km">-3134.8311998606864</Y>
        <Z units="km">-4386.483622608443</Z>
        <X_DOT units="km/s">1.5486973714780072</X_DOT>
        <Y_DOT units="km/s">6.72926020986471</Y_DOT>
        <Z_DOT units="km/s">-3.3774861659227873</Z_DOT>
        <X_DDOT units="km/s**2">-0.005263281244107872</X_DDOT>
        <Y_DDOT units="km/s**2">0.004058941006688425</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005679565219257688</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:42:32.000</EPOCH>
        <X units="km">4148.355769425334</X>
        <Y units="km">-2724.0860723024257</Y>
        <Z units="km">-4578.756375993598</Z>
        <X_DOT units="km/s">1.2295483264709723</X_DOT>
        <Y_DOT units="km/s">6.956922939769383</Y_DOT>
        <Z_DOT units="km/s">-3.0291199419169925</Z_DOT>
        <X_DDOT units="km/s**2">-0.005370873637005832</X_DDOT>
        <Y_DDOT units="km/s**2">0.0035268725451410915</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005928113034891186</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:43:32.000</EPOCH>
        <X units="km">4212.407809491634</X>
        <Y units="km">-2300.6491238607105</Y>
        <Z units="km">-4749.696243955666</Z>
        <X_DOT units="km/s">0.9046947623744415</X_DOT>
        <Y_DOT units="km/s">7.152156922152295</Y_DOT>
        <Z_DOT units="km/s">-2.6666673244163785</Z_DOT>
        <X_DDOT units="km/s**2">-0.005453358649428008</X_DDOT>
        <Y_DDOT units="km/s**2">0.002978406974423232</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006148929131640096</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:44:32.000</EPOCH>
        <X units="km">4256.835406231718</X>
        <Y units="km">-1866.4940560356602</Y>
        <Z units="km">-4898.508597046192</Z>
        <X_DOT units="km/s">0.5756551022259389</X_DOT>
        <Y_DOT units="km/s">7.3140554163291505</Y_DOT>
        <Z_DOT units="km/s">-2.291823733850911</Z_DOT>
        <X_DDOT units="km/s**2">-0.005510357020155739</X_DDOT>
        <Y_DDOT units="km/s**2">0.0024161255118528772</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006340985417597189</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:45:32.000</EPOCH>
        <X units="km">4281.433442943804</X>
        <Y units="km">-1423.6442884037397</Y>
        <Z units="km">-5024.5022999684825</Z>
        <X_DOT units="km/s">0.24396689547424108</X_DOT>
        <Y_DOT units="km/s">7.441868531487253</Y_DOT>
        <Z_DOT units="km/s">-1.9063421828475429</Z_DOT>
        <X_DDOT units="km/s**2">-0.005541610693291258</X_DDOT>
        <Y_DDOT units="km/s**2">0.0018426731414132927</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006503390989263437</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:46:32.000</EPOCH>
        <X units="km">4286.08944714527</X>
        <Y units="km">-974.1634405457255</Y>
        <Z units="km">-5127.092917596622</Z>
        <X_DOT units="km/s">-0.0888204895572256</X_DOT>
        <Y_DOT units="km/s">7.53500666702384</Y_DOT>
        <Z_DOT units="km/s">-1.5120249180244185</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055469838892657445</X_DDOT>
        <Y_DDOT units="km/s**2">0.0012607457163120838</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006635396242516411</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:47:32.000</EPOCH>
        <X units="km">4270.7840792432025</X>
        <Y units="km">-520.1456309104199</Y>
        <Z units="km">-5205.805412533677</Z>
        <X_DOT units="km/s">-0.4211532189313401</X_DOT>
        <Y_DOT units="km/s">7.59304317218479</Y_DOT>
        <Z_DOT units="km/s">-1.1107148367316435</Z_DOT>
        <X_DDOT units="km/s**2">-0.005526463557879182</X_DDOT>
        <Y_DDOT units="km/s**2">6.730768450663264E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006736396260724951</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:48:32.000</EPOCH>
        <X units="km">4235.591179564285</X>
        <Y units="km">-63.7056398025784</Y>
        <Z units="km">-5260.27632201601</Z>
        <X_DOT units="km/s">-0.7514803550249896</X_DOT>
        <Y_DOT units="km/s">7.615716214173515</Y_DOT>
        <Z_DOT units="km/s">-0.7042867225491293</Z_DOT>
        <X_DDOT units="km/s**2">-0.005480159214684937</X_DDOT>
        <Y_DDOT units="km/s**2">8.242463311282398E-5</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006805933466140251</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:49:32.000</EPOCH>
        <X units="km">4180.677374331495</X>
        <Y units="km">393.03101579633227</Y>
        <Z units="km">-5290.255404621479</Z>
        <X_DOT units="km/s">-1.0782611902572912</X_DOT>
        <Y_DOT units="km/s">7.602929848224446</Y_DOT>
        <Z_DOT units="km/s">-0.2946383440449553</Z_DOT>
        <X_DDOT units="km/s**2">-0.005408302165771474</X_DDOT>
        <Y_DDOT units="km/s**2">-5.084416479964714E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006843699525336762</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:50:32.000</EPOCH>
        <X units="km">4106.301243375811</X>
        <Y units="km">847.938047605188</Y>
        <Z units="km">-5295.606749923295</Z>
        <X_DOT units="km/s">-1.3999725161648617</X_DOT>
        <Y_DOT units="km/s">7.554754287447486</Y_DOT>
        <Z_DOT units="km/s">0.11631853828766008</Z_DOT>
        <X_DDOT units="km/s**2">-0.005311244129624554</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0010967548922265439</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00684953650409913</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:51:32.000</EPOCH>
        <X units="km">4012.8120545405686</X>
        <Y units="km">1298.8983536453254</Y>
        <Z units="km">-5276.309346931987</Z>
        <X_DOT units="km/s">-1.715115791997094</X_DOT>
        <Y_DOT units="km/s">7.471425374517969</Y_DOT>
        <Z_DOT units="km/s">0.5266672118576025</Z_DOT>
        <X_DDOT units="km/s**2">-0.005189455268243716</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0016797634209184409</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006823437271710116</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:52:32.000</EPOCH>
        <X units="km">3900.6480718617727</X>
        <Y units="km">1743.8139203458238</Y>
        <Z units="km">-5232.4571098686765</Z>
        <X_DOT units="km/s">-2.0222241778354317</X_DOT>
        <Y_DOT units="km/s">7.35334326148079</Y_DOT>
        <Z_DOT units="km/s">0.9344950536417038</Z_DOT>
        <X_DDOT units="km/s**2">-0.005043521643007932</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002254744105751856</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006765545159047763</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:53:32.000</EPOCH>
        <X units="km">3770.3344466776903</X>
        <Y units="km">2180.615621929415</Y>
        <Z units="km">-5164.258362497927</Z>
        <X_DOT units="km/s">-2.3198693982650767</X_DOT>
        <Y_DOT units="km/s">7.2010703080289</Y_DOT>
        <Z_DOT units="km/s">1.3379025291581002</Z_DOT>
        <X_DDOT units="km/s**2">-0.004874142113910827</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0028190152856237068</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006676152879208781</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:54:32.000</EPOCH>
        <X units="km">3622.4807028239998</X>
        <Y units="km">2607.2728705977443</Y>
        <Z units="km">-5072.03478490205</Z>
        <X_DOT units="km/s">-2.6066684038332157</X_DOT>
        <Y_DOT units="km/s">7.015328212578789</Y_DOT>
        <Z_DOT units="km/s">1.7350121048639493</Z_DOT>
        <X_DDOT units="km/s**2">-0.004682124703693647</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003369949412616391</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006555700723504224</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:55:32.000</EPOCH>
        <X units="km">3457.777828996347</X>
        <Y units="km">3021.803072009076</Y>
        <Z units="km">-4956.219829186251</Z>
        <X_DOT units="km/s">-2.8812897989008337</X_DOT>
        <Y_DOT units="km/s">6.796994394274595</Y_DOT>
        <Z_DOT units="km/s">2.1239770309836965</Z_DOT>
        <X_DDOT units="km/s**2">-0.004468382451075254</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0039049853649764125</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006404774049591038</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:56:32.000</EPOCH>
        <X units="km">3276.9949932007116</X>
        <Y units="km">3422.2808417394926</Y>
        <Z units="km">-4817.356613151213</Z>
        <X_DOT units="km/s">-3.1424600060210834</X_DOT>
        <Y_DOT units="km/s">6.547097647686124</Y_DOT>
        <Z_DOT units="km/s">2.502989952891582</Z_DOT>
        <X_DDOT units="km/s**2">-0.004233928779697575</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004421640368115451</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0062241000821810265</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:57:32.000</EPOCH>
        <X units="km">3080.975895954721</X>
        <Y units="km">3806.8469398285874</Y>
        <Z units="km">-4656.095303443391</Z>
        <X_DOT units="km/s">-3.3889691386402423</X_DOT>
        <Y_DOT units="km/s">6.26681309540493</Y_DOT>
        <Z_DOT units="km/s">2.870291310502327</Z_DOT>
        <X_DDOT units="km/s**2">-0.003979872411561735</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004917521468037044</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0060145440501845615</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:58:32.000</EPOCH>
        <X units="km">2870.634780542359</X>
        <Y units="km">4173.716882120968</Y>
        <Z units="km">-4473.190002081215</Z>
        <X_DOT units="km/s">-3.619676555701824</X_DOT>
        <Y_DOT units="km/s">5.957456466970295</Y_DOT>
        <Z_DOT units="km/s">3.2241774866508943</Z_DOT>
        <X_DDOT units="km/s**2">-0.0037074118556164096</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005390336505237402</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005777104687280151</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T00:59:32.000</EPOCH>
        <X units="km">2646.952120153445</X>
        <Y units="km">4521.18918891193</Y>
        <Z units="km">-4269.495152546191</Z>
        <X_DOT units="km/s">-3.833516073623831</X_DOT>
        <Y_DOT units="km/s">5.620477735559307</Y_DOT>
        <Z_DOT units="km/s">3.5630086671483343</Z_DOT>
        <X_DDOT units="km/s**2">-0.003417829503773415</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005837904540981571</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005512909125739691</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:00:32.000</EPOCH>
        <X units="km">2410.9700031521584</X>
        <Y units="km">4847.653233375922</Y>
        <Z units="km">-4045.9614838113916</Z>
        <X_DOT units="km/s">-4.029500813097211</X_DOT>
        <Y_DOT units="km/s">5.2574541466414635</Y_DOT>
        <Z_DOT units="km/s">3.885216377068033</Z_DOT>
        <X_DDOT units="km/s**2">-0.0031124853679657515</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006258165691869951</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005223207215872276</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:01:32.000</EPOCH>
        <X units="km">2163.7872390107864</X>
        <Y units="km">5151.596654385381</Y>
        <Z units="km">-3803.631512747026</Z>
        <X_DOT units="km/s">-4.206727660203978</X_DOT>
        <Y_DOT units="km/s">4.870082675319966</Y_DOT>
        <Z_DOT units="km/s">4.189310659826736</Z_DOT>
        <X_DDOT units="km/s**2">-0.0027928104929346295</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00664919033273895</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004909365305672624</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:02:32.000</EPOCH>
        <X units="km">1906.554208611965</X>
        <Y units="km">5431.61230060022</Y>
        <Z units="km">-3543.63462728529</Z>
        <X_DOT units="km/s">-4.364381323460211</X_DOT>
        <Y_DOT units="km/s">4.460171951353345</Y_DOT>
        <Z_DOT units="km/s">4.473886867758799</Z_DOT>
        <X_DDOT units="km/s**2">-0.0024603000802413317</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0070091876321395135</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0045728595171722125</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:03:32.000</EPOCH>
        <X units="km">1640.4674836622532</X>
        <Y units="km">5686.404675109647</Y>
        <Z units="km">-3267.1817745383296</Z>
        <X_DOT units="km/s">-4.5017379705368175</X_DOT>
        <Y_DOT units="km/s">4.029633692869916</Y_DOT>
        <Z_DOT units="km/s">4.737632035121588</Z_DOT>
        <X_DDOT units="km/s**2">-0.0021165063595574318</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007336513388865537</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004215268557596234</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:04:32.000</EPOCH>
        <X units="km">1366.7642408693475</X>
        <Y units="km">5914.79585242311</Y>
        <Z units="km">-2975.5597797371984</Z>
        <X_DOT units="km/s">-4.618168430584941</X_DOT>
        <Y_DOT units="km/s">3.5804736915521507</Y_DOT>
        <Z_DOT units="km/s">4.979330806796918</Z_DOT>
        <X_DDOT units="km/s**2">-0.0017630312436051317</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00762967714222253</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0038382661047341254</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:05:32.000</EPOCH>
        <X units="km">1086.7164973143417</X>
        <Y units="km">6115.73084222023</Y>
        <Z units="km">-2670.125323392461</Z>
        <X_DOT units="km/s">-4.713140950279044</X_DOT>
        <Y_DOT units="km/s">3.11478239358162</Y_DOT>
        <Z_DOT units="km/s">5.197870898349586</Z_DOT>
        <X_DDOT units="km/s**2">-0.001401518803214058</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007887348532897513</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003443612806947274</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:06:32.000</EPOCH>
        <X units="km">801.6251940977929</X>
        <Y units="km">6288.282376966385</Y>
        <Z units="km">-2352.298605463939</Z>
        <X_DOT units="km/s">-4.786223493876302</X_DOT>
        <Y_DOT units="km/s">2.6347251218998333</Y_DOT>
        <Z_DOT units="km/s">5.39224806555316</Z_DOT>
        <X_DDOT units="km/s**2">-0.001033647598847609</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008108362895383373</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0030331479389777752</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:07:32.000</EPOCH>
        <X units="km">512.8141558553997</X>
        <Y units="km">6431.655103265685</Y>
        <Z units="km">-2023.5567265663287</Z>
        <X_DOT units="km/s">-4.837085579763994</X_DOT>
        <Y_DOT units="km/s">2.1425319863634407</Y_DOT>
        <Z_DOT units="km/s">5.5615705639786555</Z_DOT>
        <X_DDOT units="km/s**2">-6.611229046500823E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008291726066894144</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0026087807552039846</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:08:32.000</EPOCH>
        <X units="km">221.62395412594074</X>
        <Y units="km">6545.189159642644</Y>
        <Z units="km">-1685.4268173262576</Z>
        <X_DOT units="km/s">-4.86549964811624</X_DOT>
        <Y_DOT units="km/s">1.6404875291593846</Y_DOT>
        <Z_DOT units="km/s">5.7050630817488885</Z_DOT>
        <X_DDOT units="km/s**2">-2.8566886059369455E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008436618401559614</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002172481582230254</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:09:32.000</EPOCH>
        <X units="km">-70.59429718665352</X>
        <Y units="km">6628.36312630365</Y>
        <Z units="km">-1339.4789479450114</Z>
        <X_DOT units="km/s">-4.8713419563982585</X_DOT>
        <Y_DOT units="km/s">1.1309201534068802</Y_DOT>
        <Z_DOT units="km/s">5.822070131076231</Z_DOT>
        <X_DDOT units="km/s**2">9.097941231706941E-5</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008542397982386174</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001726272692720613</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:10:32.000</EPOCH>
        <X units="km">-362.485185882165</X>
        <Y units="km">6680.796335316414</Y>
        <Z units="km">-987.3188508085116</Z>
        <X_DOT units="km/s">-4.854593001531812</X_DOT>
        <Y_DOT units="km/s">0.6161913832168071</Y_DOT>
        <Z_DOT units="km/s">5.912058886711807</Z_DOT>
        <X_DDOT units="km/s**2">4.670836995782864E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008608603027002164</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0012722190022102964</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:11:32.000</EPOCH>
        <X units="km">-652.695256678752</X>
        <Y units="km">6702.250532546886</Y>
        <Z units="km">-630.5804896236327</Z>
        <X_DOT units="km/s">-4.81533746956247</X_DOT>
        <Y_DOT units="km/s">0.09868500361667241</Y_DOT>
        <Z_DOT units="km/s">5.974621461928401</Z_DOT>
        <X_DDOT units="km/s**2">8.409105501127731E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00863495348655734</Y_DDOT>
        <Z_DDOT units="km/s**2">8.124186302778337E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:12:32.000</EPOCH>
        <X units="km">-939.8792492981468</X>
        <Y units="km">6692.630885596809</Y>
        <Z units="km">-270.91850904843966</Z>
        <X_DOT units="km/s">-4.75376371564178</X_DOT>
        <Y_DOT units="km/s">-0.4192038713086871</Y_DOT>
        <Z_DOT units="km/s">6.009476615127948</Z_DOT>
        <X_DDOT units="km/s**2">0.00121073907019821</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008621351840311644</Y_DDOT>
        <Z_DDOT units="km/s**2">3.4899336695616524E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:13:32.000</EPOCH>
        <X units="km">-1222.7062913727702</X>
        <Y units="km">6651.98633487978</Y>
        <Z units="km">89.9994008749544</Z>
        <X_DOT units="km/s">-4.670162779050519</X_DOT>
        <Y_DOT units="km/s">-0.9350797539532043</Y_DOT>
        <Z_DOT units="km/s">6.0164708825987105</Z_DOT>
        <X_DDOT units="km/s**2">0.0015748686230307458</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00856788309142478</Y_DDOT>
        <Z_DDOT units="km/s**2">-1.1592091537404192E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:14:32.000</EPOCH>
        <X units="km">-1499.8660184652767</X>
        <Y units="km">6580.5092878484475</Y>
        <Z units="km">450.5001909793934</Z>
        <X_DOT units="km/s">-4.564926939839013</X_DOT>
        <Y_DOT units="km/s">-1.446557714709724</Y_DOT>
        <Z_DOT units="km/s">5.9955791353400185</Z_DOT>
        <X_DDOT units="km/s**2">0.0019316264036369681</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008474813972245905</Y_DDOT>
        <Z_DDOT units="km/s**2">-5.801838651093079E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:15:32.000</EPOCH>
        <X units="km">-1770.0745939397436</X>
        <Y units="km">6478.534659230548</Y>
        <Z units="km">808.9131553640815</Z>
        <X_DOT units="km/s">-4.438547825444311</X_DOT>
        <Y_DOT units="km/s">-1.9512742423590446</Y_DOT>
        <Z_DOT units="km/s">5.946904560217842</Z_DOT>
        <X_DDOT units="km/s**2">0.0022793748599664507</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00834259137000761</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0010416602308997323</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:16:32.000</EPOCH>
        <X units="km">-2032.080601976849</X>
        <Y units="km">6346.538262937274</Y>
        <Z units="km">1163.577615443441</Z>
        <X_DOT units="km/s">-4.291614077359902</X_DOT>
        <Y_DOT units="km/s">-2.446897986940135</Y_DOT>
        <Z_DOT units="km/s">5.870678068007716</Z_DOT>
        <X_DDOT units="km/s**2">0.0026165189321407404</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008171839986256693</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0014982293797112022</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:17:32.000</EPOCH>
        <X units="km">-2284.6707876799087</X>
        <Y units="km">6185.134564065342</Y>
        <Z units="km">1512.8505513995738</Z>
        <X_DOT units="km/s">-4.12480858958034</X_DOT>
        <Y_DOT units="km/s">-2.9311403395828632</Y_DOT>
        <Z_DOT units="km/s">5.767257133119098</Z_DOT>
        <X_DDOT units="km/s**2">0.0029415130829918254</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007963359245617556</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0019477947166612589</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:18:32.000</EPOCH>
        <X units="km">-2526.6756189694534</X>
        <Y units="km">5995.073802115901</Y>
        <Z units="km">1855.1141471375506</Z>
        <X_DOT units="km/s">-3.9389053321205036</X_DOT>
        <Y_DOT units="km/s">-3.4017658047840436</Y_DOT>
        <Z_DOT units="km/s">5.637124071974488</Z_DOT>
        <X_DDOT units="km/s**2">0.003252868094182424</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007718119471594701</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002388292970805419</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:19:32.000</EPOCH>
        <X units="km">-2756.9746458077743</X>
        <Y units="km">5777.238499191477</Y>
        <Z units="km">2188.7832153252602</Z>
        <X_DOT units="km/s">-3.7347657744168385</X_DOT>
        <Y_DOT units="km/s">-3.856602121730145</Y_DOT>
        <Z_DOT units="km/s">5.480883769135632</Z_DOT>
        <X_DDOT units="km/s**2">0.0035491576033547267</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0074372573490937765</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0028177033120632073</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:20:32.000</EPOCH>
        <X units="km">-2974.5016332266196</X>
        <Y units="km">5532.639369499443</Y>
        <Z units="km">2512.3124697068897</Z>
        <X_DOT units="km/s">-3.513334924856982</X_DOT>
        <Y_DOT units="km/s">-4.29355009250654</Y_DOT>
        <Z_DOT units="km/s">5.299260862327275</Z_DOT>
        <X_DDOT units="km/s**2">0.00382902435889661</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007122070695191898</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003234056265496924</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:21:32.000</EPOCH>
        <X units="km">-3178.249445647673</X>
        <Y units="km">5262.410648980209</Y>
        <Z units="km">2824.203612608594</Z>
        <X_DOT units="km/s">-3.2756370040547114</X_DOT>
        <Y_DOT units="km/s">-4.71059307637826</Y_DOT>
        <Z_DOT units="km/s">5.093096399505079</Z_DOT>
        <X_DDOT units="km/s**2">0.004091186170042119</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006774012561434699</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0036354423901842907</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:22:32.000</EPOCH>
        <X units="km">-3367.274661081712</X>
        <Y units="km">4967.804866284451</Y>
        <Z units="km">3123.0122064018037</Z>
        <X_DOT units="km/s">-3.022770770790956</X_DOT>
        <Y_DOT units="km/s">-5.1058061107736865</Y_DOT>
        <Z_DOT units="km/s">4.863343983049328</Z_DOT>
        <X_DDOT units="km/s**2">0.004334441531133476</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006394684692597396</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004020020690951377</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:23:32.000</EPOCH>
        <X units="km">-3540.7018949652124</X>
        <Y units="km">4650.187078639783</Y>
        <Z units="km">3407.3542986512807</Z>
        <X_DOT units="km/s">-2.755904520778848</X_DOT>
        <Y_DOT units="km/s">-5.477364621147212</Y_DOT>
        <Z_DOT units="km/s">4.611065418039148</Z_DOT>
        <X_DDOT units="km/s**2">0.004557674899966506</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0059858303684369755</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0043860267322529</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:24:32.000</EPOCH>
        <X units="km">-3697.727814637955</X>
        <Y units="km">4311.028598368273</Y>
        <Z units="km">3675.9127717467104</Z>
        <X_DOT units="km/s">-2.4762707795832477</X_DOT>
        <Y_DOT units="km/s">-5.823552683534503</Y_DOT>
        <Z_DOT units="km/s">4.337425883374559</Z_DOT>
        <X_DDOT units="km/s**2">0.004759861611221804</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005549326656500159</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004731780424501099</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:25:32.000</EPOCH>
        <X units="km">-3837.6248267787696</X>
        <Y units="km">3951.9002379356734</Y>
        <Z units="km">3927.4433889958073</Z>
        <X_DOT units="km/s">-2.1851607121325687</X_DOT>
        <Y_DOT units="km/s">-6.142770805343424</Y_DOT>
        <Z_DOT units="km/s">4.0436886462649735</Z_DOT>
        <X_DDOT units="km/s**2">0.004940072407055245</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005087176105551735</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005055693454155413</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:26:32.000</EPOCH>
        <X units="km">-3959.744421494255</X>
        <Y units="km">3574.4651034268536</Y>
        <Z units="km">4160.780510438792</Z>
        <X_DOT units="km/s">-1.883918272304615</X_DOT>
        <Y_DOT units="km/s">-6.433543191741579</Y_DOT>
        <Z_DOT units="km/s">3.7312093422940293</Z_DOT>
        <X_DDOT units="km/s**2">0.005097477567988773</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004601497910665972</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005356276329895799</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:27:32.000</EPOCH>
        <X units="km">-4063.5201581940655</X>
        <Y units="km">3180.4709682432594</Y>
        <Z units="km">4374.842453026081</Z>
        <X_DOT units="km/s">-1.5739341170473062</X_DOT>
        <Y_DOT units="km/s">-6.6945244669083745</Y_DOT>
        <Z_DOT units="km/s">3.4014298449005116</Z_DOT>
        <X_DDOT units="km/s**2">0.005231350628313966</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004094518582491329</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005632145018220823</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:28:32.000</EPOCH>
        <X units="km">-4148.470279881697</X>
        <Y units="km">2771.742260602866</Y>
        <Z units="km">4568.636471278721</Z>
        <X_DOT units="km/s">-1.2566393104101234</X_DOT>
        <Y_DOT units="km/s">-6.924505821413941</Y_DOT>
        <Z_DOT units="km/s">3.05587174968389</Z_DOT>
        <X_DDOT units="km/s**2">0.00534107166130473</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0035685621546670083</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0058820271428450185</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:29:32.000</EPOCH>
        <X units="km">-4214.199944038072</X>
        <Y units="km">2350.1717000853578</Y>
        <Z units="km">4741.263336121045</Z>
        <X_DOT units="km/s">-0.9334988437113266</X_DOT>
        <Y_DOT units="km/s">-7.122420559070222</Y_DOT>
        <Z_DOT units="km/s">2.696129500448952</Z_DOT>
        <X_DDOT units="km/s**2">0.005426130120641564</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0030260399648463715</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006104767723329333</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:30:32.000</EPOCH>
        <X units="km">-4260.403059872588</X>
        <Y units="km">1917.7116199996394</Y>
        <Z units="km">4891.921491233634</Z>
        <X_DOT units="km/s">-0.6060049988476766</X_DOT>
        <Y_DOT units="km/s">-7.287349018771609</Y_DOT>
        <Z_DOT units="km/s">2.3238631853450786</Z_DOT>
        <X_DDOT units="km/s**2">0.0054861272255884545</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0024694400462715845</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006299334429475489</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:31:32.000</EPOCH>
        <X units="km">-4286.863723358297</X>
        <Y units="km">1476.3650137526345</Y>
        <Z units="km">5019.910768017331</Z>
        <X_DOT units="km/s">-0.2756705824660076</X_DOT>
        <Y_DOT units="km/s">-7.418522849103979</Y_DOT>
        <Z_DOT units="km/s">1.9407910328300422</Z_DOT>
        <X_DDOT units="km/s**2">0.0055207778786451785</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0019013161683493042</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00646482232916236</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:32:32.000</EPOCH>
        <X units="km">-4293.457243150772</X>
        <Y units="km">1028.1763446611444</Y>
        <Z units="km">5124.635642082554</Z>
        <X_DOT units="km/s">0.05597794064444823</X_DOT>
        <Y_DOT units="km/s">-7.515328615853756</Y_DOT>
        <Z_DOT units="km/s">1.5486816384911761</Z_DOT>
        <X_DDOT units="km/s**2">0.005529912105633711</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0013242765661957278</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006600458108514378</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:33:32.000</EPOCH>
        <X units="km">-4280.1507522088905</X>
        <Y units="km">575.2221597680955</Y>
        <Z units="km">5205.608016077152</Z>
        <X_DOT units="km/s">0.38740738601600916</X_DOT>
        <Y_DOT units="km/s">-7.577310724992314</Y_DOT>
        <Z_DOT units="km/s">1.1493459549854068</Z_DOT>
        <X_DDOT units="km/s**2">0.005513476009477931</X_DDOT>
        <Y_DDOT units="km/s**2">-7.409724006484466E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006705603744581997</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:34:32.000</EPOCH>
        <X units="km">-4247.003401686188</X>
        <Y units="km">119.60154919411985</Y>
        <Z units="km">5262.4495156367475</Z>
        <X_DOT units="km/s">0.7170848304164071</X_DOT>
        <Y_DOT units="km/s">-7.604173646247011</Y_DOT>
        <Z_DOT units="km/s">0.7446290785075902</Z_DOT>
        <X_DDOT units="km/s**2">0.005471532230311221</X_DDOT>
        <Y_DDOT units="km/s**2">-1.5408599177268423E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006779759612097365</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:35:32.000</EPOCH>
        <X units="km">-4194.166135438157</X>
        <Y units="km">-336.5735066294279</Y>
        <Z units="km">5294.893287278307</Z>
        <X_DOT units="km/s">1.0434846054074642</X_DOT>
        <Y_DOT units="km/s">-7.595783424997339</Y_DOT>
        <Z_DOT units="km/s">0.33640186625888996</Z_DOT>
        <X_DDOT units="km/s**2">0.005404259906005992</X_DDOT>
        <Y_DDOT units="km/s**2">4.336811295891214E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006822567007357964</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:36:32.000</EPOCH>
        <X units="km">-4121.881045288884</X>
        <Y units="km">-791.1878588455132</Y>
        <Z units="km">5302.78528915556</Z>
        <X_DOT units="km/s">1.3650952734353576</X_DOT>
        <Y_DOT units="km/s">-7.552168472952851</Y_DOT>
        <Z_DOT units="km/s">-0.07344757964409387</Z_DOT>
        <X_DDOT units="km/s**2">0.005311954128770984</X_DDOT>
        <Y_DDOT units="km/s**2">0.0010196203061782793</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006833810073900795</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:37:32.000</EPOCH>
        <X units="km">-4030.4803090140995</X>
        <Y units="km">-1242.132937684955</Y>
        <Z units="km">5286.085067747936</Z>
        <X_DOT units="km/s">1.6804265561268348</X_DOT>
        <Y_DOT units="km/s">-7.473519630876108</Y_DOT>
        <Z_DOT units="km/s">-0.4830225255098427</Z_DOT>
        <X_DDOT units="km/s**2">0.00519502489511294</X_DDOT>
        <Y_DDOT units="km/s**2">0.0016010279270888101</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006813417116371583</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:38:32.000</EPOCH>
        <X units="km">-3920.384714821045</X>
        <Y units="km">-1687.316481801286</Y>
        <Z units="km">5244.866015756573</Z>
        <X_DOT units="km/s">1.9880161843558317</X_DOT>
        <Y_DOT units="km/s">-7.36018949950629</Y_DOT>
        <Z_DOT units="km/s">-0.8904262795927751</Z_DOT>
        <X_DDOT units="km/s**2">0.00505399554821402</X_DDOT>
        <Y_DDOT units="km/s**2">0.0021752176400476318</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006761461290878111</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:39:32.000</EPOCH>
        <X units="km">-3792.1017779323597</X>
        <Y units="km">-2124.6722054776506</Y>
        <Z units="km">5179.315108725088</Z>
        <X_DOT units="km/s">2.2864366396431692</X_DOT>
        <Y_DOT units="km/s">-7.212691037812758</Y_DOT>
        <Z_DOT units="km/s">-1.2937708880825634</Z_DOT>
        <X_DDOT units="km/s**2">0.004889500713638372</X_DDOT>
        <Y_DDOT units="km/s**2">0.002739532552998869</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006678160662153259</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:40:32.000</EPOCH>
        <X units="km">-3646.2234567045393</X>
        <Y units="km">-2552.169359795603</Y>
        <Z units="km">5089.7321201815</Z>
        <X_DOT units="km/s">2.574301756565559</X_DOT>
        <Y_DOT units="km/s">-7.031695430756777</Y_DOT>
        <Z_DOT units="km/s">-1.6911858153348476</Z_DOT>
        <X_DDOT units="km/s**2">0.0047022837312512755</X_DDOT>
        <Y_DDOT units="km/s**2">0.0032913573735854867</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006563877620047875</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:41:32.000</EPOCH>
        <X units="km">-3483.4234775246036</X>
        <Y units="km">-2967.822144079316</Y>
        <Z units="km">4976.528317403523</Z>
        <X_DOT units="km/s">2.850273156084745</X_DOT>
        <Y_DOT units="km/s">-6.818029231856784</Y_DOT>
        <Z_DOT units="km/s">-2.080826569737151</Z_DOT>
        <X_DDOT units="km/s**2">0.004493193588310697</X_DDOT>
        <Y_DDOT units="km/s**2">0.0038281304340578855</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00641911765023011</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:42:32.000</EPOCH>
        <X units="km">-3304.4542795236803</X>
        <Y units="km">-3369.698924341581</Y>
        <Z units="km">4840.224642233464</Z>
        <X_DOT units="km/s">3.113066480070201</X_DOT>
        <Y_DOT units="km/s">-6.572670789028563</Y_DOT>
        <Z_DOT units="km/s">-2.4608832363713247</Z_DOT>
        <X_DDOT units="km/s**2">0.004263181360870497</X_DDOT>
        <Y_DDOT units="km/s**2">0.004347355548241727</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006244527456488266</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:43:32.000</EPOCH>
        <X units="km">-3110.1435919156793</X>
        <Y units="km">-3755.9312160626705</Y>
        <Z units="km">4681.449383702453</Z>
        <X_DOT units="km/s">3.361457397784841</X_DOT>
        <Y_DOT units="km/s">-6.296745965395986</Y_DOT>
        <Z_DOT units="km/s">-2.829588877557208</Z_DOT>
        <X_DDOT units="km/s**2">0.00401329617290931</X_DDOT>
        <Y_DDOT units="km/s**2">0.0048466136464941694</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006040892434715303</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:44:32.000</EPOCH>
        <X units="km">-2901.390658504542</X>
        <Y units="km">-4124.722389432827</Y>
        <Z units="km">4500.935351556711</Z>
        <X_DOT units="km/s">3.594287355738717</X_DOT>
        <Y_DOT units="km/s">-5.991523170027501</Y_DOT>
        <Z_DOT units="km/s">-3.185227762451538</Z_DOT>
        <X_DDOT units="km/s**2">0.0037446806849607854</X_DDOT>
        <Y_DDOT units="km/s**2">0.00532357413410009</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005809133501490941</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:45:32.000</EPOCH>
        <X units="km">-2679.1621255969117</X>
        <Y units="km">-4474.356056184194</Y>
        <Z units="km">4299.516562101298</Z>
        <X_DOT units="km/s">3.8104690430945363</X_DOT>
        <Y_DOT units="km/s">-5.658407716835021</Y_DOT>
        <Z_DOT units="km/s">-3.5261433871393577</Z_DOT>
        <X_DDOT units="km/s**2">0.003458566126457095</X_DDOT>
        <Y_DDOT units="km/s**2">0.005776005918335026</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00555030328316237</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:46:32.000</EPOCH>
        <X units="km">-2444.4876111986237</X>
        <Y units="km">-4803.2040983315455</Y>
        <Z units="km">4078.1244500778635</Z>
        <X_DOT units="km/s">4.008991545736638</X_DOT>
        <Y_DOT units="km/s">-5.2989355331573735</Y_DOT>
        <Z_DOT units="km/s">-3.8507462471028724</Z_DOT>
        <X_DDOT units="km/s**2">0.0031562668884928756</X_DDOT>
        <Y_DDOT units="km/s**2">0.0062017880494814725</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005265581674444457</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:47:32.000</EPOCH>
        <X units="km">-2198.454974955358</X>
        <Y units="km">-5109.734300530272</Y>
        <Z units="km">3837.7836225617857</Z>
        <X_DOT units="km/s">4.188925163193148</X_DOT>
        <Y_DOT units="km/s">-4.914766242824286</Y_DOT>
        <Z_DOT units="km/s">-4.157521324590127</Z_DOT>
        <X_DDOT units="km/s**2">0.00283917469625491</X_DDOT>
        <Y_DDOT units="km/s**2">0.006598919921453437</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00495627077880009</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:48:32.000</EPOCH>
        <X units="km">-1942.205309810158</X>
        <Y units="km">-5392.517549345539</Y>
        <Z units="km">3579.6071730886583</Z>
        <X_DOT units="km/s">4.3494258638325975</X_DOT>
        <Y_DOT units="km/s">-4.507675651737969</Y_DOT>
        <Z_DOT units="km/s">-4.445035254241421</Z_DOT>
        <X_DDOT units="km/s**2">0.0025087523829227594</X_DDOT>
        <Y_DDOT units="km/s**2">0.006965530978388567</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004623789246200426</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:49:32.000</EPOCH>
        <X units="km">-1676.9276777844782</X>
        <Y units="km">-5650.2345645046</Y>
        <Z units="km">3304.7915763884953</Z>
        <X_DOT units="km/s">4.489739355141459</X_DOT>
        <Y_DOT units="km/s">-4.079547667197891</Y_DOT>
        <Z_DOT units="km/s">-4.711943131369479</Z_DOT>
        <X_DDOT units="km/s**2">0.0021665272894058614</X_DDOT>
        <Y_DDOT units="km/s**2">0.007299889874628656</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004269666027281408</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:50:32.000</EPOCH>
        <X units="km">-1403.85361363561</X>
        <Y units="km">-5881.682129171767</Y>
        <Z units="km">3014.611186205923</Z>
        <X_DOT units="km/s">4.609204747427291</X_DOT>
        <Y_DOT units="km/s">-3.6323656853078004</Y_DOT>
        <Z_DOT units="km/s">-4.956994928534313</Z_DOT>
        <X_DDOT units="km/s**2">0.0018140843168184758</X_DDOT>
        <Y_DDOT units="km/s**2">0.00760041303694754</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0038955335663802344</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:51:32.000</EPOCH>
        <X units="km">-1124.251421392762</X>
        <Y units="km">-6085.778788436779</Y>
        <Z units="km">2710.4123607036345</Z>
        <X_DOT units="km/s">4.707257790981076</X_DOT>
        <Y_DOT units="km/s">-3.16820348381962</Y_DOT>
        <Z_DOT units="km/s">-5.1790414875072655</Z_DOT>
        <X_DDOT units="km/s**2">0.001453058661079927</X_DDOT>
        <Y_DDOT units="km/s**2">0.007865672579714914</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003503120459424898</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:52:32.000</EPOCH>
        <X units="km">-839.4202899176915</X>
        <Y units="km">-6261.569987536094</Y>
        <Z units="km">2393.607241871869</Z>
        <X_DOT units="km/s">4.783433668568385</X_DOT>
        <Y_DOT units="km/s">-2.6892156606626463</Y_DOT>
        <Z_DOT units="km/s">-5.377040055381696</Z_DOT>
        <X_DDOT units="km/s**2">0.001085128261436127</X_DDOT>
        <Y_DDOT units="km/s**2">0.008094403525916572</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003094243606129687</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:53:32.000</EPOCH>
        <X units="km">-550.6842546650203</X>
        <Y units="km">-6408.232623824784</Y>
        <Z units="km">2065.6672171861887</Z>
        <X_DOT units="km/s">4.837369327096356</X_DOT>
        <Y_DOT units="km/s">-2.1976276611541348</Y_DOT>
        <Z_DOT units="km/s">-5.550059335458294</Z_DOT>
        <X_DDOT units="km/s**2">7.120059970013414E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008285510289591203</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0026707998893854383</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:54:32.000</EPOCH>
        <X units="km">-259.38603372376133</X>
        <Y units="km">-6525.078989174678</Y>
        <Z units="km">1728.116093456826</Z>
        <X_DOT units="km/s">4.868805334415321</X_DOT>
        <Y_DOT units="km/s">-1.6957254394642174</Y_DOT>
        <Z_DOT units="km/s">-5.697284025607577</Z_DOT>
        <X_DDOT units="km/s**2">3.3543166758753085E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008438072378292133</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0022347574180898223</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:55:32.000</EPOCH>
        <X units="km">33.119233002461804</X>
        <Y units="km">-6611.560082281318</Y>
        <Z units="km">1382.5230143835222</Z>
        <X_DOT units="km/s">4.877587249450902</X_DOT>
        <Y_DOT units="km/s">-1.185844802290052</Y_DOT>
        <Z_DOT units="km/s">-5.818018819084675</Z_DOT>
        <X_DDOT units="km/s**2">-4.2836202906236986E-5</X_DDOT>
        <Y_DDOT units="km/s**2">0.008551349277633562</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0017881463729028046</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:56:32.000</EPOCH>
        <X units="km">325.47031198059983</X>
        <Y units="km">-6667.268273305514</Y>
        <Z units="km">1030.4951547584944</Z>
        <X_DOT units="km/s">4.863666496214228</X_DOT>
        <Y_DOT units="km/s">-0.6703604848574313</Y_DOT>
        <Z_DOT units="km/s">-5.91169184523401</Z_DOT>
        <X_DDOT units="km/s**2">-4.210287004581432E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008624784483823988</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0013330494974983878</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:57:32.000</EPOCH>
        <X units="km">616.3062416091408</X>
        <Y units="km">-6691.939306341443</Y>
        <Z units="km">673.6702255352461</Z>
        <X_DOT units="km/s">4.82710073469207</X_DOT>
        <Y_DOT units="km/s">-0.1516750112887641</Y_DOT>
        <Z_DOT units="km/s">-5.977857530163729</Z_DOT>
        <X_DDOT units="km/s**2">-7.97374950561709E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.00865800865430798</Y_DDOT>
        <Z_DDOT units="km/s**2">-8.715922807767572E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:58:32.000</EPOCH>
        <X units="km">904.2727048209537</X>
        <Y units="km">-6685.453628376484</Y>
        <Z units="km">313.7088250929329</Z>
        <X_DOT units="km/s">4.768053724161254</X_DOT>
        <Y_DOT units="km/s">0.3677926069659463</Y_DOT>
        <Z_DOT units="km/s">-6.016198860278587</Z_DOT>
        <X_DDOT units="km/s**2">-0.001170110600508288</X_DDOT>
        <Y_DDOT units="km/s**2">0.008650841851207734</Y_DDOT>
        <Z_DDOT units="km/s**2">-4.0593287816524567E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T01:59:32.000</EPOCH>
        <X units="km">1188.0283782051738</X>
        <Y units="km">-6647.837036672628</Y>
        <Z units="km">-47.713327035725975</Z>
        <X_DOT units="km/s">4.686794677087267</X_DOT>
        <Y_DOT units="km/s">0.8856182795656664</Y_DOT>
        <Z_DOT units="km/s">-6.026529034521215</Z_DOT>
        <X_DDOT units="km/s**2">-0.0015374863102053163</X_DDOT>
        <Y_DDOT units="km/s**2">0.008603294857149339</Y_DDOT>
        <Z_DDOT units="km/s**2">6.174817746576485E-5</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:00:32.000</EPOCH>
        <X units="km">1466.2512270944685</X>
        <Y units="km">-6579.260639836963</Y>
        <Z units="km">-408.9132369478499</Z>
        <X_DOT units="km/s">4.58369710443864</X_DOT>
        <Y_DOT units="km/s">1.3993842964416616</Y_DOT>
        <Z_DOT units="km/s">-6.00879249426764</Z_DOT>
        <X_DDOT units="km/s**2">-0.0018977762066325933</X_DDOT>
        <Y_DDOT units="km/s**2">0.008515569548241182</Y_DDOT>
        <Z_DDOT units="km/s**2">5.292584226473402E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:01:32.000</EPOCH>
        <X units="km">1737.6447161954293</X>
        <Y units="km">-6480.040131241532</Y>
        <Z units="km">-768.2085260730078</Z>
        <X_DOT units="km/s">4.459237155958545</X_DOT>
        <Y_DOT units="km/s">1.9066907807952438</Y_DOT>
        <Z_DOT units="km/s">-5.963065323035238</Z_DOT>
        <X_DDOT units="km/s**2">-0.0022492862565603954</X_DDOT>
        <Y_DDOT units="km/s**2">0.008388058314402935</Y_DDOT>
        <Z_DDOT units="km/s**2">9.944040135268933E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:02:32.000</EPOCH>
        <X units="km">2000.9439056338917</X>
        <Y units="km">-6350.634376880594</Y>
        <Z units="km">-1123.9253258309052</Z>
        <X_DOT units="km/s">4.313991461663825</X_DOT>
        <Y_DOT units="km/s">2.405167078617254</Y_DOT>
        <Z_DOT units="km/s">-5.889555011468643</Z_DOT>
        <X_DDOT units="km/s**2">-0.0025903625119991194</X_DDOT>
        <Y_DDOT units="km/s**2">0.008221342522879439</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0014550003236579788</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:03:32.000</EPOCH>
        <X units="km">2254.92140274517</X>
        <Y units="km">-6191.64332319614</Y>
        <Z units="km">-1474.4061391091616</Z>
        <X_DOT units="km/s">4.1486344835698095</X_DOT>
        <Y_DOT units="km/s">2.892483027339878</Y_DOT>
        <Z_DOT units="km/s">-5.788599586449474</Z_DOT>
        <X_DDOT units="km/s**2">-0.0029193991830334582</X_DDOT>
        <Y_DDOT units="km/s**2">0.008016190026564816</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001908882532550622</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:04:32.000</EPOCH>
        <X units="km">2498.3931405604485</X>
        <Y units="km">-6003.805233839518</Y>
        <Z units="km">-1818.0176304596096</Z>
        <X_DOT units="km/s">3.963935389345878</X_DOT>
        <Y_DOT units="km/s">3.366360046505317</Y_DOT>
        <Z_DOT units="km/s">-5.6606661066050386</Z_DOT>
        <X_DDOT units="km/s**2">-0.003234846493221861</X_DDOT>
        <Y_DDOT units="km/s**2">0.00777355172465617</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002353916147555759</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:05:32.000</EPOCH>
        <X units="km">2730.223954723166</X>
        <Y units="km">-5787.993267746639</Y>
        <Z units="km">-2153.1583071517466</Z>
        <X_DOT units="km/s">3.7607544622713966</X_DOT>
        <Y_DOT units="km/s">3.8245819939653694</Y_DOT>
        <Z_DOT units="km/s">-5.506348529944485</Z_DOT>
        <X_DDOT units="km/s**2">-0.0035352182736183868</X_DDOT>
        <Y_DDOT units="km/s**2">0.007494557189098013</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002788007401468975</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:06:32.000</EPOCH>
        <X units="km">2949.332931509594</X>
        <Y units="km">-5545.211414265886</Y>
        <Z units="km">-2478.266053668992</Z>
        <X_DOT units="km/s">3.540039064463303</X_DOT>
        <Y_DOT units="km/s">4.265005732111311</Y_DOT>
        <Z_DOT units="km/s">-5.326364962802744</Z_DOT>
        <X_DDOT units="km/s**2">-0.0038190992526970567</X_DDOT>
        <Y_DDOT units="km/s**2">0.007180509376210159</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003209113468484303</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:07:32.000</EPOCH>
        <X units="km">3154.698500722355</X>
        <Y units="km">-5276.589804369209</Y>
        <Z units="km">-2791.8254828874906</Z>
        <X_DOT units="km/s">3.302819172864423</X_DOT>
        <Y_DOT units="km/s">4.685571349973984</Y_DOT>
        <Z_DOT units="km/s">-5.1215543026961745</Z_DOT>
        <X_DDOT units="km/s**2">-0.0040851520010248095</X_DDOT>
        <Y_DDOT units="km/s**2">0.006832878448755155</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0036152524418160375</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:08:32.000</EPOCH>
        <X units="km">3345.363248467754</X>
        <Y units="km">-4983.379420177693</Y>
        <Z units="km">-3092.375068034574</Z>
        <X_DOT units="km/s">3.050202509895658</X_DOT>
        <Y_DOT units="km/s">5.084311988721751</Y_DOT>
        <Z_DOT units="km/s">-4.892872291063269</Z_DOT>
        <X_DDOT units="km/s**2">-0.004332123491426543</X_DDOT>
        <Y_DDOT units="km/s**2">0.00645329473943716</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004004513017433976</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:09:32.000</EPOCH>
        <X units="km">3520.4384262115386</X>
        <Y units="km">-4666.946228121969</Y>
        <Z units="km">-3378.514020581785</Z>
        <X_DOT units="km/s">2.783369292965471</X_DOT>
        <Y_DOT units="km/s">5.459363220111472</Y_DOT>
        <Z_DOT units="km/s">-4.6413869951521445</Z_DOT>
        <X_DDOT units="km/s**2">-0.004558851237601693</X_DDOT>
        <Y_DDOT units="km/s**2">0.006043540892374055</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00437506382992152</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:10:32.000</EPOCH>
        <X units="km">3679.1081340243163</X>
        <Y units="km">-4328.764764015749</Y>
        <Z units="km">-3648.908880478796</Z>
        <X_DOT units="km/s">2.503566629178796</X_DOT>
        <Y_DOT units="km/s">5.808971929800311</Y_DOT>
        <Z_DOT units="km/s">-4.368273741498602</Z_DOT>
        <X_DDOT units="km/s**2">-0.00476426897666671</X_DDOT>
        <Y_DDOT units="km/s**2">0.00560554322439274</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0047251623884545174</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:11:32.000</EPOCH>
        <X units="km">3820.633157569097</X>
        <Y units="km">-3970.411201127583</Y>
        <Z units="km">-3902.2997865737534</Z>
        <X_DOT units="km/s">2.2121025835762707</X_DOT>
        <Y_DOT units="km/s">6.131504660089562</Y_DOT>
        <Z_DOT units="km/s">-4.0748095264885</Z_DOT>
        <X_DDOT units="km/s**2">-0.004947411863890337</X_DDOT>
        <Y_DDOT units="km/s**2">0.0051413623530084844</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00505316356329679</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:12:32.000</EPOCH>
        <X units="km">3944.3544401384565</X>
        <Y units="km">-3593.5559349748496</Y>
        <Z units="km">-4137.506396682574</Z>
        <X_DOT units="km/s">1.9103399510488688</X_DOT>
        <Y_DOT units="km/s">6.425455369624753</Y_DOT>
        <Z_DOT units="km/s">-3.7623669323930007</Z_DOT>
        <X_DDOT units="km/s**2">-0.005107421150931521</X_DDOT>
        <Y_DDOT units="km/s**2">0.004653183142613771</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005357527575992702</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:13:32.000</EPOCH>
        <X units="km">4049.696172907361</X>
        <Y units="km">-3199.9557210167145</Y>
        <Z units="km">-4353.433428555765</Z>
        <X_DOT units="km/s">1.5996897636971958</X_DOT>
        <Y_DOT units="km/s">6.689452570798352</Y_DOT>
        <Z_DOT units="km/s">-3.432407579981504</Z_DOT>
        <X_DDOT units="km/s**2">-0.005243548322154484</X_DDOT>
        <Y_DDOT units="km/s**2">0.004143304024671993</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00563682744958285</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:14:32.000</EPOCH>
        <X units="km">4136.168488517439</X>
        <Y units="km">-2791.4454036756915</Y>
        <Z units="km">-4549.075794933891</Z>
        <X_DOT units="km/s">1.2816045668278409</X_DOT>
        <Y_DOT units="km/s">6.9222658090660705</Y_DOT>
        <Z_DOT units="km/s">-3.086475151335196</Z_DOT>
        <X_DDOT units="km/s**2">-0.005355158667049223</X_DDOT>
        <Y_DDOT units="km/s**2">0.003614125751547118</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0058897558786431305</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:15:32.000</EPOCH>
        <X units="km">4203.3697451375565</X>
        <Y units="km">-2369.929277154979</Y>
        <Z units="km">-4723.52330797059</Z>
        <X_DOT units="km/s">0.957571497989598</X_DOT>
        <Y_DOT units="km/s">7.1228114520693016</Y_DOT>
        <Z_DOT units="km/s">-2.7261880187841148</Z_DOT>
        <X_DDOT units="km/s**2">-0.005441734270394216</X_DDOT>
        <Y_DDOT units="km/s**2">0.003068139646963843</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006115131482716668</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:16:32.000</EPOCH>
        <X units="km">4250.988390240466</X>
        <Y units="km">-1937.3721203301984</Y>
        <Z units="km">-4875.96493052047</Z>
        <X_DOT units="km/s">0.6291052044430493</X_DOT>
        <Y_DOT units="km/s">7.290157760324178</Y_DOT>
        <Z_DOT units="km/s">-2.353231517957125</Z_DOT>
        <X_DDOT units="km/s**2">-0.005502876405525012</X_DDOT>
        <Y_DDOT units="km/s**2">0.002507915418956001</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006311904410731807</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:17:32.000</EPOCH>
        <X units="km">4278.804395483033</X>
        <Y units="km">-1495.789949568423</Y>
        <Z units="km">-5005.692554124441</Z>
        <X_DOT units="km/s">0.29774063522116057</X_DOT>
        <Y_DOT units="km/s">7.4235292152621</Y_DOT>
        <Z_DOT units="km/s">-1.9693499047523184</Z_DOT>
        <X_DDOT units="km/s**2">-0.005538307319880025</X_DDOT>
        <Y_DDOT units="km/s**2">0.0019360886034993838</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006479161268237101</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:18:32.000</EPOCH>
        <X units="km">4286.690256264157</X>
        <Y units="km">-1047.2405346564144</Y>
        <Z units="km">-5112.10428596157</Z>
        <X_DOT units="km/s">-0.03497425552709605</X_DOT>
        <Y_DOT units="km/s">7.522310084554996</Y_DOT>
        <Z_DOT units="km/s">-1.5763380375940748</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055478714058454495</X_DDOT>
        <Y_DDOT units="km/s**2">0.0013553477088232605</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006616129343691601</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:19:32.000</EPOCH>
        <X units="km">4274.6115517462895</X>
        <Y units="km">-593.8137240972912</Y>
        <Z units="km">-5194.707229558556</Z>
        <X_DOT units="km/s">-0.36748585691503216</X_DOT>
        <Y_DOT units="km/s">7.586047208898427</Y_DOT>
        <Z_DOT units="km/s">-1.1760328276333634</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055315357537765565</X_DDOT>
        <Y_DDOT units="km/s**2">7.684211316430586E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006722180114580433</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:20:32.000</EPOCH>
        <X units="km">4242.627063349442</X>
        <Y units="km">-137.62162685530973</Y>
        <Z units="km">-5253.119746639262</Z>
        <X_DOT units="km/s">-0.6982422643512766</X_DOT>
        <Y_DOT units="km/s">7.6144519987239</Y_DOT>
        <Z_DOT units="km/s">-0.7703045005632841</Z_DOT>
        <X_DDOT units="km/s**2">-0.0054893900878953865</X_DDOT>
        <Y_DDOT units="km/s**2">1.7806391725205275E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006796832018735931</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:21:32.000</EPOCH>
        <X units="km">4190.888451947152</X>
        <Y units="km">319.21130180887576</Y>
        <Z units="km">-5287.073190140457</Z>
        <X_DOT units="km/s">-1.0257006203149606</X_DOT>
        <Y_DOT units="km/s">7.607401633635092</Y_DOT>
        <Z_DOT units="km/s">-0.36104771446035233</Z_DOT>
        <X_DDOT units="km/s**2">-0.005421646089518801</X_DDOT>
        <Y_DDOT units="km/s**2">-4.1295556444080725E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00683975248088664</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:22:32.000</EPOCH>
        <X units="km">4119.639496198307</X>
        <Y units="km">774.5582224679371</Y>
        <Z units="km">-5296.413101099858</Z>
        <X_DOT units="km/s">-1.3483343963382317</X_DOT>
        <Y_DOT units="km/s">7.564939461679005</Y_DOT>
        <Z_DOT units="km/s">0.049827421478831284</Z_DOT>
        <X_DDOT units="km/s**2">-0.005328636115721571</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0010018689552278909</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006850759189085858</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:23:32.000</EPOCH>
        <X units="km">4029.2148966242003</X>
        <Y units="km">1226.2998736329807</Y>
        <Z units="km">-5281.099864821535</Z>
        <X_DOT units="km/s">-1.6646405802535393</X_DOT>
        <Y_DOT units="km/s">7.487274599840381</Y_DOT>
        <Z_DOT units="km/s">0.46040438225227875</Z_DOT>
        <X_DDOT units="km/s**2">-0.0052108113250543975</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0015859211864805883</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006829820620243266</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:24:32.000</EPOCH>
        <X units="km">3920.0386521736805</X>
        <Y units="km">1672.3344860546513</Y>
        <Z units="km">-5241.20882442566</Z>
        <X_DOT units="km/s">-1.9731467335618804</X_DOT>
        <Y_DOT units="km/s">7.3747807413557185</Y_DOT>
        <Z_DOT units="km/s">0.868769271453816</Z_DOT>
        <X_DDOT units="km/s**2">-0.005068739225287087</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00216238362919335</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0067770558184562825</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:25:32.000</EPOCH>
        <X units="km">3792.622018099135</X>
        <Y units="km">2110.5876019001253</Y>
        <Z units="km">-5176.9298525781805</Z>
        <X_DOT units="km/s">-2.2724178847719787</X_DOT>
        <Y_DOT units="km/s">7.227994179553307</Y_DOT>
        <Z_DOT units="km/s">1.2730198301482711</Z_DOT>
        <X_DDOT units="km/s**2">-0.004903100661305897</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002728567048663386</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006692733434172357</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:26:32.000</EPOCH>
        <X units="km">3647.5610559805195</X>
        <Y units="km">2539.0217521888835</Y>
        <Z units="km">-5088.566384855809</Z>
        <X_DOT units="km/s">-2.5610632257377977</X_DOT>
        <Y_DOT units="km/s">7.047611061910653</Y_DOT>
        <Z_DOT units="km/s">1.6712743662160727</Z_DOT>
        <X_DDOT units="km/s**2">-0.004714686264238412</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0032818342985706573</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006577270036373895</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:27:32.000</EPOCH>
        <X units="km">3485.5337886734587</X>
        <Y units="km">2955.645946807277</Y>
        <Z units="km">-4976.533920817571</Z>
        <X_DOT units="km/s">-2.8377425793685687</X_DOT>
        <Y_DOT units="km/s">6.834483891856116</Y_DOT>
        <Z_DOT units="km/s">2.0616805610137177</Z_DOT>
        <X_DDOT units="km/s**2">-0.004504392385589859</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003819612691909982</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006431227713931185</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:28:32.000</EPOCH>
        <X units="km">3307.2969748106234</X>
        <Y units="km">3358.524932584452</Y>
        <Z units="km">-4841.358001412113</Z>
        <X_DOT units="km/s">-3.101172608587747</X_DOT>
        <Y_DOT units="km/s">6.5896172995048685</Y_DOT>
        <Z_DOT units="km/s">2.4424241112781924</Z_DOT>
        <X_DDOT units="km/s**2">-0.004273216542635458</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00433940598926569</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006255310985987095</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:29:32.000</EPOCH>
        <X units="km">3113.6825192444776</X>
        <Y units="km">3745.788176288599</Y>
        <Z units="km">-4683.671673836353</Z>
        <X_DOT units="km/s">-3.3501327380591834</X_DOT>
        <Y_DOT units="km/s">6.3141631059910255</Y_DOT>
        <Z_DOT units="km/s">2.8117371655002525</Z_DOT>
        <X_DDOT units="km/s**2">-0.00402225240351335</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004838805948264927</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006050363044696943</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:30:32.000</EPOCH>
        <X units="km">2905.5935374759</X>
        <Y units="km">4115.638530981362</Y>
        <Z units="km">-4504.212457363691</Z>
        <X_DOT units="km/s">-3.583470761964904</X_DOT>
        <Y_DOT units="km/s">6.009414709320483</Y_DOT>
        <Z_DOT units="km/s">3.1679065154878914</Z_DOT>
        <X_DDOT units="km/s**2">-0.0037526843423929105</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0053155033816531605</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0058173613568274305</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:31:32.000</EPOCH>
        <X units="km">2684.00009366052</X>
        <Y units="km">4466.360545935848</Y>
        <Z units="km">-4303.818825967186</Z>
        <X_DOT units="km/s">-3.8001081129923056</X_DOT>
        <Y_DOT units="km/s">5.676800822708807</Y_DOT>
        <Z_DOT units="km/s">3.5092815055194952</Z_DOT>
        <X_DDOT units="km/s**2">-0.003465781596751092</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00576729867525761</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005557412653605738</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:32:32.000</EPOCH>
        <X units="km">2449.934633216446</X>
        <Y units="km">4796.3283822671665</Y>
        <Z units="km">-4083.426225764605</Z>
        <X_DOT units="km/s">-3.9990447696536204</X_DOT>
        <Y_DOT units="km/s">5.317878599173366</Y_DOT>
        <Z_DOT units="km/s">3.834281623328921</Z_DOT>
        <X_DDOT units="km/s**2">-0.00316289206017345</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0061921117210955124</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005271747340792769</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:33:32.000</EPOCH>
        <X units="km">2204.4871323690495</X>
        <Y units="km">5104.013298528297</Y>
        <Z units="km">-3844.062647398881</Z>
        <X_DOT units="km/s">-4.179363781100055</X_DOT>
        <Y_DOT units="km/s">4.934326178710898</Y_DOT>
        <Z_DOT units="km/s">4.141403739152617</Z_DOT>
        <X_DDOT units="km/s**2">-0.0028454357452112047</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006587991224996849</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00496171336322814</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:34:32.000</EPOCH>
        <X units="km">1948.7999881558167</X>
        <Y units="km">5387.99067277493</Y>
        <Z units="km">-3586.8437754306747</Z>
        <X_DOT units="km/s">-4.340235390691897</X_DOT>
        <Y_DOT units="km/s">4.527934696703715</Y_DOT>
        <Z_DOT units="km/s">4.4292289611844655</Z_DOT>
        <X_DDOT units="km/s**2">-0.0025148979516765395</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006953123352302978</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004628769560056622</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:35:32.000</EPOCH>
        <X units="km">1684.0626734747075</X>
        <Y units="km">5646.946529984297</Y>
        <Z units="km">-3312.9677386529615</Z>
        <X_DOT units="km/s">-4.480920741727824</X_DOT>
        <Y_DOT units="km/s">4.1005997942577315</Y_DOT>
        <Z_DOT units="km/s">4.696429078007528</Z_DOT>
        <X_DDOT units="km/s**2">-0.0021728221763560904</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00728583967942879</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004274478548500146</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:36:32.000</EPOCH>
        <X units="km">1411.5061826899453</X>
        <Y units="km">5879.6835462109775</Y>
        <Z units="km">-3023.709486934092</Z>
        <X_DOT units="km/s">-4.60077515090754</X_DOT>
        <Y_DOT units="km/s">3.65431267298087</Y_DOT>
        <Z_DOT units="km/s">4.941772560886129</Z_DOT>
        <X_DDOT units="km/s**2">-0.0018208028004783445</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007584624423298782</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0039004991753917822</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:37:32.000</EPOCH>
        <X units="km">1132.397294109707</X>
        <Y units="km">6085.126503460548</Y>
        <Z units="km">-2720.4148217520133</Z>
        <X_DOT units="km/s">-4.699250937286631</X_DOT>
        <Y_DOT units="km/s">3.191150738264937</Y_DOT>
        <Z_DOT units="km/s">5.164130101187422</Z_DOT>
        <X_DDOT units="km/s**2">-0.001460477591400797</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007848120924847619</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0035085785767503723</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:38:32.000</EPOCH>
        <X units="km">848.0326763184607</X>
        <Y units="km">6262.327171946659</Y>
        <Z units="km">-2404.4941089925837</Z>
        <X_DOT units="km/s">-4.775899796669426</X_DOT>
        <Y_DOT units="km/s">2.7132678764380187</Y_DOT>
        <Z_DOT units="km/s">5.362479660643767</Z_DOT>
        <X_DDOT units="km/s**2">-0.0010935200549013263</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008075137366883213</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0031005438864576064</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:39:32.000</EPOCH>
        <X units="km">559.7328658849895</X>
        <Y units="km">6410.468599151792</Y>
        <Z units="km">-2077.4157038484163</Z>
        <X_DOT units="km/s">-4.830374713561226</X_DOT>
        <Y_DOT units="km/s">2.2228844122165516</Y_DOT>
        <Z_DOT units="km/s">5.535911014647491</Z_DOT>
        <X_DDOT units="km/s**2">-7.216316741859848E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008264651710612816</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002678293635622284</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:40:32.000</EPOCH>
        <X units="km">268.83614437499466</X>
        <Y units="km">6528.868787923762</Y>
        <Z units="km">-1740.6991187679791</Z>
        <X_DOT units="km/s">-4.862431404955506</X_DOT>
        <Y_DOT units="km/s">1.7222767937111</Y_DOT>
        <Z_DOT units="km/s">5.6836297712743455</Z_DOT>
        <X_DDOT units="km/s**2">-3.4653407127946753E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00841581583900704</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0022437888844955324</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:41:32.000</EPOCH>
        <X units="km">-23.307657123390314</X>
        <Y units="km">6616.983748694353</Y>
        <Z units="km">-1395.9079663673297</Z>
        <X_DOT units="km/s">-4.871929292354437</X_DOT>
        <Y_DOT units="km/s">1.2137670528365554</Y_DOT>
        <Z_DOT units="km/s">5.804960851246654</Z_DOT>
        <X_DDOT units="km/s**2">3.0038874134636697E-5</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008527958898901709</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0017990441288568935</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:42:32.000</EPOCH>
        <X units="km">-315.3433975990633</X>
        <Y units="km">6674.409913789776</Y>
        <Z units="km">-1044.6427100292428</Z>
        <X_DOT units="km/s">-4.858832000503703</X_DOT>
        <Y_DOT units="km/s">0.6997120893564778</Y_DOT>
        <Z_DOT units="km/s">5.899351416558712</Z_DOT>
        <X_DDOT units="km/s**2">4.063489140883408E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008600589837296115</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0013461180226465132</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:43:32.000</EPOCH>
        <X units="km">-605.9168814510015</X>
        <Y units="km">6700.885904702717</Y>
        <Z units="km">-688.5332555754425</Z>
        <X_DOT units="km/s">-4.823207383357928</X_DOT>
        <Y_DOT units="km/s">0.18249282696053082</Y_DOT>
        <Z_DOT units="km/s">5.966373237984895</Z_DOT>
        <X_DDOT units="km/s**2">7.806612964290327E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008633399130687992</Y_DDOT>
        <Z_DDOT units="km/s**2">8.871039582934846E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:44:32.000</EPOCH>
        <X units="km">-893.6811012535999</X>
        <Y units="km">6696.293646099701</Y>
        <Z units="km">-329.23141791083196</Z>
        <X_DOT units="km/s">-4.765227079774605</X_DOT>
        <Y_DOT units="km/s">-0.33549671025224914</Y_DOT>
        <Z_DOT units="km/s">6.005724494163975</Z_DOT>
        <X_DDOT units="km/s**2">0.0011512525710933516</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008626259709480793</Y_DDOT>
        <Z_DDOT units="km/s**2">4.2412054571018407E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:45:32.000</EPOCH>
        <X units="km">-1177.3024398614145</X>
        <Y units="km">6660.658823234388</Y>
        <Z units="km">31.596703097056377</Z>
        <X_DOT units="km/s">-4.68516560335741</X_DOT>
        <Y_DOT units="km/s">-0.8518603527258196</Y_DOT>
        <Z_DOT units="km/s">6.017230997393664</Z_DOT>
        <X_DDOT units="km/s**2">0.0015164183070189112</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008579227082506191</Y_DDOT>
        <Z_DDOT units="km/s**2">-4.069796969371572E-5</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:46:32.000</EPOCH>
        <X units="km">-1455.4668040813503</X>
        <Y units="km">6594.150682316207</Y>
        <Z units="km">392.27840301986345</Z>
        <X_DOT units="km/s">-4.583398972730066</X_DOT>
        <Y_DOT units="km/s">-1.3642107240638708</Y_DOT>
        <Z_DOT units="km/s">6.000846843669221</Z_DOT>
        <X_DDOT units="km/s**2">0.0018744806892289616</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008492538669522855</Y_DDOT>
        <Z_DDOT units="km/s**2">-5.052113103509923E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:47:32.000</EPOCH>
        <X units="km">-1726.8856625718652</X>
        <Y units="km">6497.0811762341045</Y>
        <Z units="km">751.1420749914139</Z>
        <X_DOT units="km/s">-4.460402890316511</X_DOT>
        <Y_DOT units="km/s">-1.8701801160921383</Y_DOT>
        <Z_DOT units="km/s">5.956654486853402</Z_DOT>
        <X_DDOT units="km/s**2">0.0022237959667392804</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00836661235218625</Y_DDOT>
        <Z_DDOT units="km/s**2">-9.672827524240137E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:48:32.000</EPOCH>
        <X units="km">-1990.3019611649145</X>
        <Y units="km">6369.903460848109</Y>
        <Z units="km">1106.5248990537766</Z>
        <X_DOT units="km/s">-4.316750479430161</X_DOT>
        <Y_DOT units="km/s">-2.367431253850713</Y_DOT>
        <Z_DOT units="km/s">5.884864239166958</Z_DOT>
        <X_DDOT units="km/s**2">0.0025627617230767233</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008202044256440768</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0014247886563235849</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:49:32.000</EPOCH>
        <X units="km">-2244.4958894450224</X>
        <Y units="km">6213.209749827482</Y>
        <Z units="km">1456.7804844277616</Z>
        <X_DOT units="km/s">-4.153109591132959</X_DOT>
        <Y_DOT units="km/s">-2.8536679048481166</Y_DOT>
        <Z_DOT units="km/s">5.785813202435724</Z_DOT>
        <X_DDOT units="km/s**2">0.002889823942354949</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007999605781574527</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0018756279048903572</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:50:32.000</EPOCH>
        <X units="km">-2488.2904731553986</X>
        <Y units="km">6027.728538725637</Y>
        <Z units="km">1800.286430741237</Z>
        <X_DOT units="km/s">-3.9702396939134363</X_DOT>
        <Y_DOT units="km/s">-3.3266452878878976</Y_DOT>
        <Z_DOT units="km/s">5.6599636367190795</Z_DOT>
        <X_DDOT units="km/s**2">0.003203483845012437</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007760239893311712</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0023177312132539284</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:51:32.000</EPOCH>
        <X units="km">-2720.5569678298266</X>
        <Y units="km">5814.321211630899</Y>
        <Z units="km">2135.451774710208</Z>
        <X_DOT units="km/s">-3.7689883607519747</X_DOT>
        <Y_DOT units="km/s">-3.7841802378813143</Y_DOT>
        <Z_DOT units="km/s">5.5079007750734545</Z_DOT>
        <X_DDOT units="km/s**2">0.0035023044684731066</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007485056700311162</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002749070275393772</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:52:32.000</EPOCH>
        <X units="km">-2940.220029966999</X>
        <Y units="km">5573.978046311314</Y>
        <Z units="km">2460.7242893552016</Z>
        <X_DOT units="km/s">-3.5502873695914636</X_DOT>
        <Y_DOT units="km/s">-4.224161084278564</Y_DOT>
        <Z_DOT units="km/s">5.330330095272521</Z_DOT>
        <X_DDOT units="km/s**2">0.003784916969134909</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007175328335310312</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0031676667134491565</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:53:32.000</EPOCH>
        <X units="km">-3146.262643066851</X>
        <Y units="km">5307.813636274602</Y>
        <Z units="km">2774.597603545261</Z>
        <X_DOT units="km/s">-3.3151484346132927</X_DOT>
        <Y_DOT units="km/s">-4.644557202078691</Y_DOT>
        <Z_DOT units="km/s">5.1280740613120885</Z_DOT>
        <X_DDOT units="km/s**2">0.004050026623221612</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006832483163915598</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003571600796852619</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:54:32.000</EPOCH>
        <X units="km">-3337.730776932433</X>
        <Y units="km">5017.061750583932</Y>
        <Z units="km">3075.6181104905404</Z>
        <X_DOT units="km/s">-3.064658587032715</X_DOT>
        <Y_DOT units="km/s">-5.043428195809351</Y_DOT>
        <Z_DOT units="km/s">4.902068349472171</Z_DOT>
        <X_DDOT units="km/s**2">0.004296418505146927</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006458099345713047</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003959019899388394</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:55:32.000</EPOCH>
        <X units="km">-3513.7377598009793</X>
        <Y units="km">4703.069654601998</Y>
        <Z units="km">3362.391634746902</Z>
        <X_DOT units="km/s">-2.799975225376236</X_DOT>
        <Y_DOT units="km/s">-5.418932678395506</Y_DOT>
        <Z_DOT units="km/s">4.653357575592439</Z_DOT>
        <X_DDOT units="km/s**2">0.00452296282313635</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006053897773973434</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004328146663297458</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:56:32.000</EPOCH>
        <X units="km">-3673.4683441019524</X>
        <Y units="km">4367.29191707179</Y>
        <Z units="km">3633.5898283510915</Z>
        <X_DOT units="km/s">-2.5223208563858184</X_DOT>
        <Y_DOT units="km/s">-5.76933660846011</Y_DOT>
        <Z_DOT units="km/s">4.3830905420389605</Z_DOT>
        <X_DDOT units="km/s**2">0.004728619892935429</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005621734421770376</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004677286840567352</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:57:32.000</EPOCH>
        <X units="km">-3816.182447941946</X>
        <Y units="km">4011.283731079528</Y>
        <Z units="km">3887.9562678661955</Z>
        <X_DOT units="km/s">-2.2329775488132766</X_DOT>
        <Y_DOT units="km/s">-6.0930211513134935</Y_DOT>
        <Z_DOT units="km/s">4.0925150246019175</Z_DOT>
        <X_DDOT units="km/s**2">0.004912444731504864</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005163592123835629</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005004836782554993</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:58:32.000</EPOCH>
        <X units="km">-3941.2185557844596</X>
        <Y units="km">3636.6937784754523</Y>
        <Z units="km">4124.312225383439</Z>
        <X_DOT units="km/s">-1.933281123421622</X_DOT>
        <Y_DOT units="km/s">-6.388490030692843</Y_DOT>
        <Z_DOT units="km/s">3.782972121264334</Z_DOT>
        <X_DDOT units="km/s**2">0.005073591253670953</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004681571824955574</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005309290550102131</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T02:59:32.000</EPOCH>
        <X units="km">-4047.9967632211515</X>
        <Y units="km">3245.2566692490645</Y>
        <Z units="km">4341.562087891528</Z>
        <X_DOT units="km/s">-1.6246151035006917</X_DOT>
        <Y_DOT units="km/s">-6.6543763402046245</Y_DOT>
        <Z_DOT units="km/s">3.4558901864225047</Z_DOT>
        <X_DDOT units="km/s**2">0.005211316055769605</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004177883327182665</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005589246617318418</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:00:32.000</EPOCH>
        <X units="km">-4136.021452218125</X>
        <Y units="km">2838.7849891582423</Y>
        <Z units="km">4538.69840088805</Z>
        <X_DOT units="km/s">-1.3084044511288595</X_DOT>
        <Y_DOT units="km/s">-6.889448785404152</Y_DOT>
        <Z_DOT units="km/s">3.112778375716668</Z_DOT>
        <X_DDOT units="km/s**2">0.005324981771403986</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0036548355696018023</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005843414143238515</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:01:32.000</EPOCH>
        <X units="km">-4204.883584760518</X>
        <Y units="km">2419.1609905949213</Y>
        <Z units="km">4714.80651366211</Z>
        <X_DOT units="km/s">-0.9861091152733051</X_DOT>
        <Y_DOT units="km/s">-7.092617329514347</Y_DOT>
        <Z_DOT units="km/s">2.755219828147383</Z_DOT>
        <X_DDOT units="km/s**2">0.005414059985537148</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0031148264758674208</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006070618786613028</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:02:32.000</EPOCH>
        <X units="km">-4254.262604408553</X>
        <Y units="km">1988.3279632248104</Y>
        <Z units="km">4869.06880532225</Z>
        <X_DOT units="km/s">-0.6592174186135524</X_DOT>
        <Y_DOT units="km/s">-7.262938217943778</Y_DOT>
        <Z_DOT units="km/s">2.3848645136043025</Z_DOT>
        <X_DDOT units="km/s**2">0.005478133694274034</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0025603324062134143</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006269808040183898</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:03:32.000</EPOCH>
        <X units="km">-4283.927936913187</X>
        <Y units="km">1548.2813223627998</Y>
        <Z units="km">5000.768472372861</Z>
        <X_DOT units="km/s">-0.3292393106973443</X_DOT>
        <Y_DOT units="km/s">-7.399618359010739</Y_DOT>
        <Z_DOT units="km/s">2.0034217753197567</Z_DOT>
        <X_DDOT units="km/s**2">0.005516899298860969</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0019938972521413726</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006440056061932526</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:04:32.000</EPOCH>
        <X units="km">-4293.740082716111</X>
        <Y units="km">1101.0594543309896</Y>
        <Z units="km">5109.292860453087</Z>
        <X_DOT units="km/s">0.0023004843107790394</X_DOT>
        <Y_DOT units="km/s">-7.502019040618248</Y_DOT>
        <Z_DOT units="km/s">1.6126525980740494</Z_DOT>
        <X_DDOT units="km/s**2">0.005530168123657308</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0014181212135088003</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006580567981989719</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:05:32.000</EPOCH>
        <X units="km">-4283.651295872035</X>
        <Y units="km">648.7343591897481</Y>
        <Z units="km">5194.136324739291</Z>
        <X_DOT units="km/s">0.3338693964509916</X_DOT>
        <Y_DOT units="km/s">-7.569658965053737</Y_DOT>
        <Z_DOT units="km/s">1.2143616342206542</Z_DOT>
        <X_DDOT units="km/s**2">0.005517867449123272</X_DDOT>
        <Y_DDOT units="km/s**2">-8.356492992673066E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006690683665172893</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:06:32.000</EPOCH>
        <X units="km">-4253.705845676827</X>
        <Y units="km">193.40213222584296</Y>
        <Z units="km">5254.902605471637</Z>
        <X_DOT units="km/s">0.6639339860262876</X_DOT>
        <Y_DOT units="km/s">-7.602216586608238</Y_DOT>
        <Z_DOT units="km/s">0.8103890207603824</Z_DOT>
        <X_DDOT units="km/s**2">0.005480041052230554</X_DDOT>
        <Y_DDOT units="km/s**2">-2.4915959463057405E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006769880910483088</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:07:32.000</EPOCH>
        <X units="km">-4204.039859057828</X>
        <Y units="km">-262.82667357693214</Y>
        <Z units="km">5291.306707091652</Z>
        <X_DOT units="km/s">0.9909669371502803</X_DOT>
        <Y_DOT units="km/s">-7.599531739322341</Y_DOT>
        <Z_DOT units="km/s">0.40260202177089677</Z_DOT>
        <X_DDOT units="km/s**2">0.005416849248147586</X_DDOT>
        <Y_DDOT units="km/s**2">3.3864866102325706E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006817778070365683</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:08:32.000</EPOCH>
        <X units="km">-4134.880743577705</X>
        <Y units="km">-717.8367611791273</Y>
        <Z units="km">5303.176271566193</Z>
        <X_DOT units="km/s">1.3134540387151101</X_DOT>
        <Y_DOT units="km/s">-7.561606544869784</Y_DOT>
        <Z_DOT units="km/s">-0.007113468518039342</Z_DOT>
        <X_DDOT units="km/s**2">0.005328568428587709</X_DDOT>
        <Y_DDOT units="km/s**2">9.250671397088796E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00683413607412836</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:09:32.000</EPOCH>
        <X units="km">-4046.546192714655</X>
        <Y units="km">-1169.5178358171484</Y>
        <Z units="km">5290.452438617653</Z>
        <X_DOT units="km/s">1.6299011224814814</X_DOT>
        <Y_DOT units="km/s">-7.488605593382007</Y_DOT>
        <Z_DOT units="km/s">-0.4168615258274612</Z_DOT>
        <X_DDOT units="km/s**2">0.0052155900938428605</X_DDOT>
        <Y_DDOT units="km/s**2">0.001507390586580309</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00681885984162958</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:10:32.000</EPOCH>
        <X units="km">-3939.442776904014</X>
        <Y units="km">-1615.7743402571828</Y>
        <Z units="km">5253.190187774743</Z>
        <X_DOT units="km/s">1.9388409278657641</X_DOT>
        <Y_DOT units="km/s">-7.380855392895744</Y_DOT>
        <Z_DOT units="km/s">-0.8247448621559734</Z_DOT>
        <X_DDOT units="km/s**2">0.005078419377263041</X_DDOT>
        <Y_DDOT units="km/s**2">0.002082929029190063</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006771999075211683</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:11:32.000</EPOCH>
        <X units="km">-3814.0641256529666</X>
        <Y units="km">-2054.5351350332535</Y>
        <Z units="km">5191.558159395888</Z>
        <X_DOT units="km/s">2.2388398629796056</X_DOT>
        <Y_DOT units="km/s">-7.238843086066559</Y_DOT>
        <Z_DOT units="km/s">-1.228873520714249</Z_DOT>
        <X_DDOT units="km/s**2">0.004917673062786454</X_DDOT>
        <Y_DDOT units="km/s**2">0.002649019984259347</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006693748419864228</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:12:32.000</EPOCH>
        <X units="km">-3670.988707864528</X>
        <Y units="km">-2483.7630797401816</Y>
        <Z units="km">5105.837954091021</Z>
        <X_DOT units="km/s">2.528504631571627</X_DOT>
        <Y_DOT units="km/s">-7.063214435828582</Y_DOT>
        <Z_DOT units="km/s">-1.6273735613142462</Z_DOT>
        <X_DDOT units="km/s**2">0.004734077098077751</X_DDOT>
        <Y_DDOT units="km/s**2">0.0032030406107375533</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006584446983771673</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:13:32.000</EPOCH>
        <X units="km">-3510.8772193220107</X>
        <Y units="km">-2901.4644716466128</Y>
        <Z units="km">4996.422912269449</Z>
        <X_DOT units="km/s">2.806488695735965</X_DOT>
        <Y_DOT units="km/s">-6.8547710847871315</Y_DOT>
        <Z_DOT units="km/s">-2.018395697659105</Z_DOT>
        <X_DDOT units="km/s**2">0.0045284636078911185</X_DDOT>
        <Y_DDOT units="km/s**2">0.003742419756843003</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006444577213729767</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:14:32.000</EPOCH>
        <X units="km">-3334.469588083949</X>
        <Y units="km">-3305.698298274203</Y>
        <Z units="km">4863.816377863198</Z>
        <X_DOT units="km/s">3.071498544593115</X_DOT>
        <Y_DOT units="km/s">-6.614467096298401</Y_DOT>
        <Z_DOT units="km/s">-2.400123847721838</Z_DOT>
        <X_DDOT units="km/s**2">0.0043017674144383185</X_DDOT>
        <Y_DDOT units="km/s**2">0.004264649847849251</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006274763122408946</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:15:32.000</EPOCH>
        <X units="km">-3142.5816103133698</X>
        <Y units="km">-3694.5852611634846</Y>
        <Z units="km">4708.629452607807</Z>
        <X_DOT units="km/s">3.322299739623295</X_DOT>
        <Y_DOT units="km/s">-6.343404788407316</Y_DOT>
        <Z_DOT units="km/s">-2.770783558299302</Z_DOT>
        <X_DDOT units="km/s**2">0.004055022073801405</X_DDOT>
        <Y_DDOT units="km/s**2">0.004767298560645918</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0060757678670983264</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:16:32.000</EPOCH>
        <X units="km">-2936.1012308069808</X>
        <Y units="km">-4066.3165288141363</Y>
        <Z units="km">4531.578249596393</Z>
        <X_DOT units="km/s">3.5577227079445537</X_DOT>
        <Y_DOT units="km/s">-6.042829875069851</Y_DOT>
        <Z_DOT units="km/s">-3.1286502648890258</Z_DOT>
        <X_DDOT units="km/s**2">0.003789355439778568</X_DDOT>
        <Y_DDOT units="km/s**2">0.005248020230585953</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005848490682377022</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:17:32.000</EPOCH>
        <X units="km">-2715.9844841901927</X>
        <Y units="km">-4419.162177751614</Y>
        <Z units="km">4333.48065714767</Z>
        <X_DOT units="km/s">3.7766682555838487</X_DOT>
        <Y_DOT units="km/s">-5.7141259323644995</Y_DOT>
        <Z_DOT units="km/s">-3.4720573482718087</Z_DOT>
        <X_DDOT units="km/s**2">0.0035059847689761173</X_DDOT>
        <Y_DDOT units="km/s**2">0.005704566935864543</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005593963172121133</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:18:32.000</EPOCH>
        <X units="km">-2483.251114394818</X>
        <Y units="km">-4751.479281832696</Y>
        <Z units="km">4115.252626334211</Z>
        <X_DOT units="km/s">3.97811277369222</X_DOT>
        <Y_DOT units="km/s">-5.358808210684153</Y_DOT>
        <Z_DOT units="km/s">-3.799403949599533</Z_DOT>
        <X_DDOT units="km/s**2">0.0032062113834470315</X_DDOT>
        <Y_DDOT units="km/s**2">0.006134799204685905</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00531334496935425</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:19:32.000</EPOCH>
        <X units="km">-2238.9798916283044</X>
        <Y units="km">-5061.719611260464</Y>
        <Z units="km">3877.903997791965</Z>
        <X_DOT units="km/s">4.161113111709088</X_DOT>
        <Y_DOT units="km/s">-4.978516817176334</Y_DOT>
        <Z_DOT units="km/s">-4.109162506394285</Z_DOT>
        <X_DDOT units="km/s**2">0.0028914149097085907</X_DDOT>
        <Y_DDOT units="km/s**2">0.006536696290791226</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005007918775670567</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:20:32.000</EPOCH>
        <X units="km">-1984.30364756763</X>
        <Y units="km">-5348.4369043329725</Y>
        <Z units="km">3622.533885664617</Z>
        <X_DOT units="km/s">4.3248110926873204</X_DOT>
        <Y_DOT units="km/s">-4.575009295947601</Y_DOT>
        <Z_DOT units="km/s">-4.399885972667904</Z_DOT>
        <X_DDOT units="km/s**2">0.0025630471155296537</X_DDOT>
        <Y_DDOT units="km/s**2">0.006908365963569477</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004679084795284428</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:21:32.000</EPOCH>
        <X units="km">-1720.4040509581143</X>
        <Y units="km">-5610.293676697172</Y>
        <Z units="km">3350.3256387145393</Z>
        <X_DOT units="km/s">4.4684376473511165</X_DOT>
        <Y_DOT units="km/s">-4.150152636746142</Y_DOT>
        <Z_DOT units="km/s">-4.670214687376291</Z_DOT>
        <X_DDOT units="km/s**2">0.0022226253684396575</X_DDOT>
        <Y_DDOT units="km/s**2">0.007248053759975319</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004328354582165552</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:22:32.000</EPOCH>
        <X units="km">-1448.5061471587783</X>
        <Y units="km">-5846.06753481638</Y>
        <Z units="km">3062.5414007442837</Z>
        <X_DOT units="km/s">4.591316544972056</X_DOT>
        <Y_DOT units="km/s">-3.7059147459643063</Y_DOT>
        <Z_DOT units="km/s">-4.918882856633569</Z_DOT>
        <X_DDOT units="km/s**2">0.0018717257424534768</X_DDOT>
        <Y_DDOT units="km/s**2">0.007554151646853813</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00395734432218068</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:23:32.000</EPOCH>
        <X units="km">-1169.8726864411656</X>
        <Y units="km">-6054.656962482021</Y>
        <Z units="km">2760.5162945051156</Z>
        <X_DOT units="km/s">4.692867700813771</X_DOT>
        <Y_DOT units="km/s">-3.2443554168352633</Y_DOT>
        <Z_DOT units="km/s">-5.144724616531503</Z_DOT>
        <X_DDOT units="km/s**2">0.0015119758020017357</X_DDOT>
        <Y_DDOT units="km/s**2">0.0078252060440378</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003567767575649899</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:24:32.000</EPOCH>
        <X units="km">-885.7982670101463</X>
        <Y units="km">-6235.086551500606</Y>
        <Z units="km">2445.6522552107963</Z>
        <X_DOT units="km/s">4.772610041707988</X_DOT>
        <Y_DOT units="km/s">-2.7676168386134354</Y_DOT>
        <Z_DOT units="km/s">-5.3466796450383205</Z_DOT>
        <X_DDOT units="km/s**2">0.0011450470944794281</X_DDOT>
        <Y_DDOT units="km/s**2">0.008059925160749664</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0031614275092097317</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:25:32.000</EPOCH>
        <X units="km">-597.6033197633551</X>
        <Y units="km">-6386.511650158486</Y>
        <Z units="km">2119.41154161217</Z>
        <X_DOT units="km/s">4.830163913279805</X_DOT>
        <Y_DOT units="km/s">-2.277913687301112</Y_DOT>
        <Z_DOT units="km/s">-5.523798293288487</Z_DOT>
        <X_DDOT units="km/s**2">7.726473851474885E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008257185600412909</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002740208649320266</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:26:32.000</EPOCH>
        <X units="km">-306.6279627328419</X>
        <Y units="km">-6508.2224056995565</Y>
        <Z units="km">1783.309954309201</Z>
        <X_DOT units="km/s">4.865253014430571</X_DOT>
        <Y_DOT units="km/s">-1.7775228430899561</Y_DOT>
        <Z_DOT units="km/s">-5.675246208616673</Z_DOT>
        <X_DDOT units="km/s**2">3.9651267031423377E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008416038191961215</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0023060681931255573</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:27:32.000</EPOCH>
        <X units="km">-14.225753950207222</X>
        <Y units="km">-6599.647179834757</Y>
        <Z units="km">1438.9097925698209</Z>
        <X_DOT units="km/s">4.877705846904262</X_DOT>
        <Y_DOT units="km/s">-1.2687727821014443</Y_DOT>
        <Z_DOT units="km/s">-5.800308423930237</Z_DOT>
        <X_DDOT units="km/s**2">1.839900675726035E-5</X_DDOT>
        <Y_DDOT units="km/s**2">0.008535713009119289</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.001861026915638069</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:28:32.000</EPOCH>
        <X units="km">278.24262786290285</X>
        <Y units="km">-6660.3553192244935</Y>
        <Z units="km">1087.8125823767793</Z>
        <X_DOT units="km/s">4.867456670097268</X_DOT>
        <Y_DOT units="km/s">-0.754032692209722</Y_DOT>
        <Z_DOT units="km/s">-5.898392890447152</Z_DOT>
        <X_DDOT units="km/s**2">-3.5992580280777824E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008615623542910579</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0014071597153304718</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:29:32.000</EPOCH>
        <X units="km">569.4157448587789</X>
        <Y units="km">-6690.059265921993</Y>
        <Z units="km">731.6516097251979</Z>
        <X_DOT units="km/s">4.834545953709962</X_DOT>
        <Y_DOT units="km/s">-0.23570136469300365</Y_DOT>
        <Z_DOT units="km/s">-5.969033433439895</Z_DOT>
        <X_DDOT units="km/s**2">-7.366906267728515E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008655369996805965</Y_DDOT>
        <Z_DDOT units="km/s**2">-9.465858431461176E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:30:32.000</EPOCH>
        <X units="km">857.9377735937505</X>
        <Y units="km">-6688.6159959229735</Y>
        <Z units="km">372.0842943318928</Z>
        <X_DOT units="km/s">4.779120323367733</X_DOT>
        <Y_DOT units="km/s">0.2838040848396198</Y_DOT>
        <Z_DOT units="km/s">-6.011892113409037</Z_DOT>
        <X_DDOT units="km/s**2">-0.0011101294813692872</X_DDOT>
        <Y_DDOT units="km/s**2">0.008654741678442837</Y_DDOT>
        <Z_DDOT units="km/s**2">-4.814588626423083E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:31:32.000</EPOCH>
        <X units="km">1142.4648600213295</X>
        <Y units="km">-6656.027777217799</Y>
        <Z units="km">10.78443988494131</Z>
        <X_DOT units="km/s">4.701431996944025</X_DOT>
        <Y_DOT units="km/s">0.8020596113783584</Y_DOT>
        <Z_DOT units="km/s">-6.026760978047708</Z_DOT>
        <X_DDOT units="km/s**2">-0.001478490023132145</X_DDOT>
        <Y_DDOT units="km/s**2">0.00861371846668721</Y_DDOT>
        <Z_DDOT units="km/s**2">-1.3956391424289779E-5</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:32:32.000</EPOCH>
        <X units="km">1421.6714253890175</X>
        <Y units="km">-6592.442242069496</Y>
        <Z units="km">-350.56560225144113</Z>
        <X_DOT units="km/s">4.601837711981649</X_DOT>
        <Y_DOT units="km/s">1.316645695311518</Y_DOT>
        <Z_DOT units="km/s">-6.013563193433622</Z_DOT>
        <X_DDOT units="km/s**2">-0.001840042012306874</X_DDOT>
        <Y_DDOT units="km/s**2">0.008532471337950058</Y_DDOT>
        <Z_DDOT units="km/s**2">4.537303238234559E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:33:32.000</EPOCH>
        <X units="km">1694.256392584018</X>
        <Y units="km">-6498.151771626148</Y>
        <Z units="km">-710.2828183629413</Z>
        <X_DOT units="km/s">4.480797147313649</X_DOT>
        <Y_DOT units="km/s">1.8251588002995738</Y_DOT>
        <Z_DOT units="km/s">-5.972353546080098</Z_DOT>
        <X_DDOT units="km/s**2">-0.0021930857018774637</X_DDOT>
        <Y_DDOT units="km/s**2">0.008411361941062475</Y_DDOT>
        <Z_DDOT units="km/s**2">9.194069445801116E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:34:32.000</EPOCH>
        <X units="km">1958.9493027410676</X>
        <Y units="km">-6373.592194399588</Y>
        <Z units="km">-1066.6914288247858</Z>
        <X_DOT units="km/s">4.338870844712025</X_DOT>
        <Y_DOT units="km/s">2.325222776957021</Y_DOT>
        <Z_DOT units="km/s">-5.903318310771058</Z_DOT>
        <X_DDOT units="km/s**2">-0.002535960106688313</X_DDOT>
        <Y_DDOT units="km/s**2">0.008250941215620531</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0013808866344120847</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:35:32.000</EPOCH>
        <X units="km">2214.516292357157</X>
        <Y units="km">-6219.340803584238</Y>
        <Z units="km">-1418.1307575338337</Z>
        <X_DOT units="km/s">4.176717639122209</X_DOT>
        <Y_DOT units="km/s">2.8145001549413333</Y_DOT>
        <Z_DOT units="km/s">-5.806774482475038</Z_DOT>
        <X_DDOT units="km/s**2">-0.002867051107259878</X_DDOT>
        <Y_DDOT units="km/s**2">0.008051947054479796</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00183600065290056</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:36:32.000</EPOCH>
        <X units="km">2459.76590175298</X>
        <Y units="km">-6036.113701629013</Y>
        <Z units="km">-1762.9630362123273</Z>
        <X_DOT units="km/s">3.9950916087526815</X_DOT>
        <Y_DOT units="km/s">3.290703266265469</Y_DOT>
        <Z_DOT units="km/s">-5.683168374056249</Z_DOT>
        <X_DDOT units="km/s**2">-0.00318479934337009</X_DDOT>
        <Y_DDOT units="km/s**2">0.007815301016960687</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0022826088922175045</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:37:32.000</EPOCH>
        <X units="km">2693.5546864772646</X>
        <Y units="km">-5824.762483891142</Y>
        <Z units="km">-2099.5811056686603</Z>
        <X_DOT units="km/s">3.7948385589620846</X_DOT>
        <Y_DOT units="km/s">3.75160514322141</Y_DOT>
        <Z_DOT units="km/s">-5.533073584952048</Z_DOT>
        <X_DDOT units="km/s**2">-0.003487707853292875</X_DDOT>
        <Y_DDOT units="km/s**2">0.007542104105263849</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0027186102987360804</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:38:32.000</EPOCH>
        <X units="km">2914.7926041657856</X>
        <Y units="km">-5586.270276571203</Y>
        <Z units="km">-2426.415976514824</Z>
        <X_DOT units="km/s">3.5768920564992945</X_DOT>
        <Y_DOT units="km/s">4.195050135231154</Y_DOT>
        <Z_DOT units="km/s">-5.357188349439826</Z_DOT>
        <X_DDOT units="km/s**2">-0.00377434941575301</X_DDOT>
        <Y_DDOT units="km/s**2">0.0072336316225316225</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0031419531222371673</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:39:32.000</EPOCH>
        <X units="km">3122.448150436405</X>
        <Y units="km">-5321.747147433038</Y>
        <Z units="km">-2741.944212460386</Z>
        <X_DOT units="km/s">3.3422690331847558</X_DOT>
        <Y_DOT units="km/s">4.618964190224142</Y_DOT>
        <Z_DOT units="km/s">-5.1563322765464426</Z_DOT>
        <X_DDOT units="km/s**2">-0.00404337355316709</X_DDOT>
        <Y_DDOT units="km/s**2">0.0068913271368703875</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0035506449358886456</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:40:32.000</EPOCH>
        <X units="km">3315.5532186203213</X>
        <Y units="km">-5032.424911029086</Y>
        <Z units="km">-3044.6951001277766</Z>
        <X_DOT units="km/s">3.0920649805535376</X_DOT>
        <Y_DOT units="km/s">5.0213647477725285</Y_DOT>
        <Z_DOT units="km/s">-4.931442497033216</Z_DOT>
        <X_DDOT units="km/s**2">-0.004293513156585185</X_DDOT>
        <Y_DDOT units="km/s**2">0.006516795581408732</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003942762371230706</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:41:32.000</EPOCH>
        <X units="km">3493.207659490995</X>
        <Y units="km">-4719.651353260221</Y>
        <Z units="km">-3333.2575703592274</Z>
        <X_DOT units="km/s">2.8274487592923028</X_DOT>
        <Y_DOT units="km/s">5.400370193188881</Y_DOT>
        <Z_DOT units="km/s">-4.683569236192875</Z_DOT>
        <X_DDOT units="km/s**2">-0.004523590694913232</X_DDOT>
        <Y_DDOT units="km/s**2">0.006111795526050551</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004316460513894324</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:42:32.000</EPOCH>
        <X units="km">3654.583518648044</X>
        <Y units="km">-4384.883903079439</Y>
        <Z units="km">-3606.2868372065323</Z>
        <X_DOT units="km/s">2.549657049474892</X_DOT>
        <Y_DOT units="km/s">5.754208824092239</Y_DOT>
        <Z_DOT units="km/s">-4.413870834395645</Z_DOT>
        <X_DDOT units="km/s**2">-0.004732523973464398</X_DDOT>
        <Y_DDOT units="km/s**2">0.0056782306619328005</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004669981907701106</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:43:32.000</EPOCH>
        <X units="km">3798.9289308349626</X>
        <Y units="km">-4029.682781981579</Y>
        <Z units="km">-3862.5107222038237</Z>
        <X_DOT units="km/s">2.259988469617355</X_DOT>
        <Y_DOT units="km/s">6.081227283562411</Y_DOT>
        <Z_DOT units="km/s">-4.123608240394866</Z_DOT>
        <X_DDOT units="km/s**2">-0.004919331409636704</X_DDOT>
        <Y_DDOT units="km/s**2">0.005218140544660635</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005001665117125425</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:44:32.000</EPOCH>
        <X units="km">3925.57165220703</X>
        <Y units="km">-3655.7036645881126</Y>
        <Z units="km">-4100.735633112759</Z>
        <X_DOT units="km/s">1.9597973944163347</X_DOT>
        <Y_DOT units="km/s">6.379898416910426</Y_DOT>
        <Z_DOT units="km/s">-3.81413900532376</Z_DOT>
        <X_DDOT units="km/s**2">-0.005083136796518719</X_DDOT>
        <Y_DDOT units="km/s**2">0.00473369064711601</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005309952800823729</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:45:32.000</EPOCH>
        <X units="km">4033.922213408182</X>
        <Y units="km">-3264.6898861203836</Y>
        <Z units="km">-4319.85216808863</Z>
        <X_DOT units="km/s">1.650487502690866</X_DOT>
        <Y_DOT units="km/s">6.648828512272857</Y_DOT>
        <Z_DOT units="km/s">-3.4869108080618556</Z_DOT>
        <X_DDOT units="km/s**2">-0.0052231735284559745</X_DDOT>
        <Y_DDOT units="km/s**2">0.004227161776973136</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005593399252024832</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:46:32.000</EPOCH>
        <X units="km">4123.476678251569</X>
        <Y units="km">-2858.4642348406082</Y>
        <Z units="km">-4518.840318134209</Z>
        <X_DOT units="km/s">1.3335050885037991</X_DOT>
        <Y_DOT units="km/s">6.886763888665202</Y_DOT>
        <Z_DOT units="km/s">-3.1434545452008416</Z_DOT>
        <X_DDOT units="km/s**2">-0.005338788266036171</X_DDOT>
        <Y_DDOT units="km/s**2">0.00370093891796229</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0058506773649986</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:47:32.000</EPOCH>
        <X units="km">4193.818994815605</X>
        <Y units="km">-2438.9203696130826</Y>
        <Z units="km">-4696.7742427732865</Z>
        <X_DOT units="km/s">1.0103321696845058</X_DOT>
        <Y_DOT units="km/s">7.092596798777918</Y_DOT>
        <Z_DOT units="km/s">-2.7853770211760205</Z_DOT>
        <X_DDOT units="km/s**2">-0.005429444021537365</X_DDOT>
        <Y_DDOT units="km/s**2">0.0031574995573655363</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006080584990544479</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:48:32.000</EPOCH>
        <X units="km">4244.622927852375</X>
        <Y units="km">-2008.0139045873207</Y>
        <Z units="km">-4852.826596073885</Z>
        <X_DOT units="km/s">0.6824794290015184</X_DOT>
        <Y_DOT units="km/s">7.265370617638239</Y_DOT>
        <Z_DOT units="km/s">-2.4143532762351825</Z_DOT>
        <X_DDOT units="km/s**2">-0.005494722649593188</X_DDOT>
        <Y_DDOT units="km/s**2">0.002599401565174258</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006282050647426267</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:49:32.000</EPOCH>
        <X units="km">4275.65356354552</X>
        <Y units="km">-1567.7532046174642</Y>
        <Z units="km">-4986.272382468821</Z>
        <X_DOT units="km/s">0.35147902403442105</X_DOT>
        <Y_DOT units="km/s">7.404284292262512</Y_DOT>
        <Z_DOT units="km/s">-2.0321185917753537</Z_DOT>
        <X_DDOT units="km/s**2">-0.00553432673162674</X_DDOT>
        <Y_DDOT units="km/s**2">0.002029270692762371</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006454138560886132</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:50:32.000</EPOCH>
        <X units="km">4286.768379835868</X>
        <Y units="km">-1120.1899364021083</Y>
        <Z units="km">-5096.492324242164</Z>
        <X_DOT units="km/s">0.018877302366489417</X_DOT>
        <Y_DOT units="km/s">7.508696031554001</Y_DOT>
        <Z_DOT units="km/s">-1.6404602141797855</Z_DOT>
        <X_DDOT units="km/s**2">-0.005548080846450696</X_DDOT>
        <Y_DDOT units="km/s**2">0.001449787760816067</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006596053003753277</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:51:32.000</EPOCH>
        <X units="km">4277.917877741811</X>
        <Y units="km">-667.4094214463438</Y>
        <Z units="km">-5182.975725059735</Z>
        <X_DOT units="km/s">-0.3137725409405643</X_DOT>
        <Y_DOT units="km/s">7.578126219928712</Y_DOT>
        <Z_DOT units="km/s">-1.2412088396210859</Z_DOT>
        <X_DDOT units="km/s**2">-0.005535932223288523</X_DDOT>
        <Y_DDOT units="km/s**2">8.636756075975696E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006707141920177854</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:52:32.000</EPOCH>
        <X units="km">4249.1457713234995</X>
        <Y units="km">-211.52083781101155</Y>
        <Z units="km">-5245.322816502692</Z>
        <X_DOT units="km/s">-0.6449178265182748</X_DOT>
        <Y_DOT units="km/s">7.6122595424425015</Y_DOT>
        <Z_DOT units="km/s">-0.8362299033575131</Z_DOT>
        <X_DDOT units="km/s**2">-0.005497950777302062</X_DDOT>
        <Y_DDOT units="km/s**2">2.736858694062669E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006786899816620967</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:53:32.000</EPOCH>
        <X units="km">4200.588736161804</X>
        <Y units="km">245.35268178237453</Y>
        <Z units="km">-5283.246577199928</Z>
        <X_DOT units="km/s">-0.9730137375570724</X_DOT>
        <Y_DOT units="km/s">7.6109463135145425</Y_DOT>
        <Z_DOT units="km/s">-0.427414717831924</Z_DOT>
        <X_DDOT units="km/s**2">-0.005434328531478306</X_DDOT>
        <Y_DDOT units="km/s**2">-3.174143346637105E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006834969909371948</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:54:32.000</EPOCH>
        <X units="km">4132.475718431002</X>
        <Y units="km">701.0840075774504</Y>
        <Z units="km">-5296.574016830012</Z>
        <X_DOT units="km/s">-1.2965306137548858</X_DOT>
        <Y_DOT units="km/s">7.574203005661676</Y_DOT>
        <Z_DOT units="km/s">-0.016671504387890317</Z_DOT>
        <X_DDOT units="km/s**2">-0.00534537843239785</X_DDOT>
        <Y_DDOT units="km/s**2">-9.068557418714634E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006851145522498419</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:55:32.000</EPOCH>
        <X units="km">4045.1268088250845</X>
        <Y units="km">1153.5519781403423</Y>
        <Z units="km">-5285.246919960543</Z>
        <X_DOT units="km/s">-1.6139611562964058</X_DOT>
        <Y_DOT units="km/s">7.5022119789439135</Y_DOT>
        <Z_DOT units="km/s">0.39408363635529203</Z_DOT>
        <X_DDOT units="km/s**2">-0.005231532570946602</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0014918802379087636</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00683537073471864</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:56:32.000</EPOCH>
        <X units="km">3938.9516877388087</X>
        <Y units="km">1600.6513256174517</Y>
        <Z units="km">-5249.322047395234</Z>
        <X_DOT units="km/s">-1.923827508576041</X_DOT>
        <Y_DOT units="km/s">7.395320416042671</Y_DOT>
        <Z_DOT units="km/s">0.8029357704708942</Z_DOT>
        <X_DDOT units="km/s**2">-0.005093339822411424</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002069754032257022</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006787740278177618</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:57:32.000</EPOCH>
        <X units="km">3814.4476501938398</X>
        <Y units="km">2040.302513483135</Y>
        <Z units="km">-5188.970795390958</Z>
        <X_DOT units="km/s">-2.2246881783413563</X_DOT>
        <Y_DOT units="km/s">7.254038472020949</Y_DOT>
        <Z_DOT units="km/s">1.207980148349707</Z_DOT>
        <X_DDOT units="km/s**2">-0.004931462923591589</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0026377806489601453</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006708498696467807</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:58:32.000</EPOCH>
        <X units="km">3672.197221026202</X>
        <Y units="km">2470.461440030033</Y>
        <Z units="km">-5104.478315772411</Z>
        <X_DOT units="km/s">-2.5151447680818766</X_DOT>
        <Y_DOT units="km/s">7.079036651821776</Y_DOT>
        <Z_DOT units="km/s">1.6073311498616774</Z_DOT>
        <X_DDOT units="km/s**2">-0.004746675007538547</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0031933136671785994</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006598038773426345</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T03:59:32.000</EPOCH>
        <X units="km">3512.8653728029535</X>
        <Y units="km">2889.1289617550165</Y>
        <Z units="km">-4996.242102596051</Z>
        <X_DOT units="km/s">-2.7938484818086913</X_DOT>
        <Y_DOT units="km/s">6.871142432422293</Y_DOT>
        <Z_DOT units="km/s">1.999131113747095</Z_DOT>
        <X_DDOT units="km/s**2">-0.004539855619285917</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00373376914851696</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006456899248229709</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:00:32.000</EPOCH>
        <X units="km">3337.196360803747</X>
        <Y units="km">3294.36019192025</Y>
        <Z units="km">-4864.7700535832255</Z>
        <X_DOT units="km/s">-3.0595063778482627</X_DOT>
        <Y_DOT units="km/s">6.6313361502536115</Y_DOT>
        <Z_DOT units="km/s">2.381559008975268</Z_DOT>
        <X_DDOT units="km/s**2">-0.004311986238433817</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004256637691101596</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006285761836065184</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:01:32.000</EPOCH>
        <X units="km">3146.010191177411</X>
        <Y units="km">3684.2735309120203</Y>
        <Z units="km">-4710.678017041152</Z>
        <X_DOT units="km/s">-3.310887338894514</X_DOT>
        <Y_DOT units="km/s">6.3607461780001735</Y_DOT>
        <Z_DOT units="km/s">2.752838907072191</Z_DOT>
        <X_DDOT units="km/s**2">-0.004064145336694002</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004759496053684857</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006085447577161113</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:02:32.000</EPOCH>
        <X units="km">2940.19874005752</X>
        <Y units="km">4057.059386566132</Y>
        <Z units="km">-4534.686837407534</Z>
        <X_DOT units="km/s">-3.546827732309876</X_DOT>
        <Y_DOT units="km/s">6.060643418190381</Y_DOT>
        <Z_DOT units="km/s">3.11124821588325</Z_DOT>
        <X_DDOT units="km/s**2">-0.0037975030004771043</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005240018296619391</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00585691254018504</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:03:32.000</EPOCH>
        <X units="km">2720.7215429859625</X>
        <Y units="km">4410.988544367447</Y>
        <Z units="km">-4337.6189148777885</Z>
        <X_DOT units="km/s">-3.7662367355236355</X_DOT>
        <Y_DOT units="km/s">5.732435144066478</Y_DOT>
        <Z_DOT units="km/s">3.4551256368876877</Z_DOT>
        <X_DDOT units="km/s**2">-0.0035133151503047655</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005695986390337805</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005601242908954052</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:04:32.000</EPOCH>
        <X units="km">2488.601275444792</X>
        <Y units="km">4744.420149346465</Y>
        <Z units="km">-4120.394296793378</Z>
        <X_DOT units="km/s">-3.96810130332684</X_DOT>
        <Y_DOT units="km/s">5.377658221065703</Y_DOT>
        <Z_DOT units="km/s">3.7828788099982873</Z_DOT>
        <X_DDOT units="km/s**2">-0.0032129173902580273</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0061253002459389005</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005319649484034481</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:05:32.000</EPOCH>
        <X units="km">2244.9189466278585</X>
        <Y units="km">5055.809263575471</Y>
        <Z units="km">-3884.0263205751535</Z>
        <X_DOT units="km/s">-4.151490755892038</X_DOT>
        <Y_DOT units="km/s">4.99797174484588</Y_DOT>
        <Z_DOT units="km/s">4.092991611746069</Z_DOT>
        <X_DDOT units="km/s**2">-0.002897718521830861</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006525987126578998</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005013461633131697</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:06:32.000</EPOCH>
        <X units="km">1990.80882979192</X>
        <Y units="km">5343.71396539414</Y>
        <Z units="km">-3629.6168299696524</Z>
        <X_DOT units="km/s">-4.315560968436044</X_DOT>
        <Y_DOT units="km/s">4.595149134141988</Y_DOT>
        <Z_DOT units="km/s">4.384031074845272</Z_DOT>
        <X_DDOT units="km/s**2">-0.0025691937574510463</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006896210402547574</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004684120726183416</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:07:32.000</EPOCH>
        <X units="km">1727.4531536077995</X>
        <Y units="km">5606.801958856212</Y>
        <Z units="km">-3358.3509882307635</Z>
        <X_DOT units="km/s">-4.459558145580255</X_DOT>
        <Y_DOT units="km/s">4.171069718840811</Y_DOT>
        <Z_DOT units="km/s">4.654653899341626</Z_DOT>
        <X_DDOT units="km/s**2">-0.002228877669568381</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007234277617130771</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004333173092773737</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:08:32.000</EPOCH>
        <X units="km">1456.0765798836976</X>
        <Y units="km">5843.85666436906</Y>
        <Z units="km">-3071.491713578073</Z>
        <X_DOT units="km/s">-4.582822165630128</X_DOT>
        <Y_DOT units="km/s">3.727709865507066</Y_DOT>
        <Z_DOT units="km/s">4.903612527847738</Z_DOT>
        <X_DDOT units="km/s**2">-0.0018783569116039133</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007538647834591898</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003962262540885274</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:09:32.000</EPOCH>
        <X units="km">1177.9404938547261</X>
        <Y units="km">6053.782764080242</Y>
        <Z units="km">-2770.373763852757</Z>
        <X_DOT units="km/s">-4.684789482178725</X_DOT>
        <Y_DOT units="km/s">3.267133684189976</Y_DOT>
        <Z_DOT units="km/s">5.129760759744315</Z_DOT>
        <X_DDOT units="km/s**2">-0.0015192627472200401</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007807938245787283</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003573122477115846</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:10:32.000</EPOCH>
        <X units="km">894.3371339220569</X>
        <Y units="km">6235.611178237327</Y>
        <Z units="km">-2456.397498725656</Z>
        <X_DOT units="km/s">-4.764995572626885</X_DOT>
        <Y_DOT units="km/s">2.7914833616828347</Y_DOT>
        <Z_DOT units="km/s">5.332058881660655</Z_DOT>
        <X_DDOT units="km/s**2">-0.001153263424322403</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008040930011057518</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0031675676693127507</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:11:32.000</EPOCH>
        <X units="km">606.5835882845142</X>
        <Y units="km">6388.503451491351</Y>
        <Z units="km">-2131.02234909967</Z>
        <X_DOT units="km/s">-4.823076925390547</X_DOT>
        <Y_DOT units="km/s">2.3029691675091666</Y_DOT>
        <Z_DOT units="km/s">5.509578294022615</Z_DOT>
        <X_DDOT units="km/s**2">-7.820564299620954E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008236573324055097</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0027474856931418118</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:12:32.000</EPOCH>
        <X units="km">316.01568633425967</X>
        <Y units="km">6511.755530917825</Y>
        <Z units="km">-1795.760024486293</Z>
        <X_DOT units="km/s">-4.858772559724257</X_DOT>
        <Y_DOT units="km/s">1.803859179771742</Y_DOT>
        <Z_DOT units="km/s">5.66150561595819</Z_DOT>
        <X_DDOT units="km/s**2">-4.0736066188750406E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008393991684066366</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0023148281044254974</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:13:32.000</EPOCH>
        <X units="km">23.981812988404297</X>
        <Y units="km">6604.8009203776</Y>
        <Z units="km">-1452.1674901232734</Z>
        <X_DOT units="km/s">-4.871925074218282</X_DOT>
        <Y_DOT units="km/s">1.2964687786338613</Y_DOT>
        <Z_DOT units="km/s">5.78714625336469</Z_DOT>
        <X_DDOT units="km/s**2">-3.090855191945566E-5</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008512485368135755</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0018716013791752666</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:14:32.000</EPOCH>
        <X units="km">-268.1633256979792</X>
        <Y units="km">6667.213198719439</Y>
        <Z units="km">-1101.839746436688</Z>
        <X_DOT units="km/s">-4.86248122211644</X_DOT>
        <Y_DOT units="km/s">0.7831499556153638</Y_DOT>
        <Z_DOT units="km/s">5.885927417454559</Z_DOT>
        <X_DDOT units="km/s**2">3.45561824388565E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008591534097887165</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001419857663129232</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:15:32.000</EPOCH>
        <X units="km">-559.0649572421265</X>
        <Y units="km">6698.707892224228</Y>
        <Z units="km">-746.4024441368592</Z>
        <X_DOT units="km/s">-4.830492013645185</X_DOT>
        <Y_DOT units="km/s">0.26628048708930085</Y_DOT>
        <Z_DOT units="km/s">5.9574005835974395</Z_DOT>
        <X_DDOT units="km/s**2">7.203146181714165E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00863079889934794</Y_DDOT>
        <Z_DDOT units="km/s**2">9.616853723096156E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:16:32.000</EPOCH>
        <X units="km">-847.3744894438138</X>
        <Y units="km">6699.143694595064</Y>
        <Z units="km">-387.5043687733345</Z>
        <X_DOT units="km/s">-4.776112347535122</X_DOT>
        <Y_DOT units="km/s">-0.25174697963186116</Y_DOT>
        <Z_DOT units="km/s">6.001243382754123</Z_DOT>
        <X_DDOT units="km/s**2">0.0010916240250467412</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008630123157307127</Y_DDOT>
        <Z_DDOT units="km/s**2">4.99199685656329E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:17:32.000</EPOCH>
        <X units="km">-1131.7557209605525</X>
        <Y units="km">6668.523030696069</Y>
        <Z units="km">-26.809828963846503</Z>
        <X_DOT units="km/s">-4.699600175848909</X_DOT>
        <Y_DOT units="km/s">-0.768535879414099</Y_DOT>
        <Z_DOT units="km/s">6.017260920243988</Z_DOT>
        <X_DDOT units="km/s**2">0.0014577820185772729</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008589532868777063</Y_DDOT>
        <Z_DDOT units="km/s**2">3.4532970199131714E-5</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:18:32.000</EPOCH>
        <X units="km">-1410.8909879167827</X>
        <Y units="km">6606.991963125317</Y>
        <Z units="km">334.009017245655</Z>
        <X_DOT units="km/s">-4.601315208100154</X_DOT>
        <Y_DOT units="km/s">-1.2816966737792819</Y_DOT>
        <Z_DOT units="km/s">6.005386518994647</Z_DOT>
        <X_DDOT units="km/s**2">0.0018171059687601236</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008509236102976155</Y_DDOT>
        <Z_DDOT units="km/s**2">-4.3017482148137497E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:19:32.000</EPOCH>
        <X units="km">-1683.4872191293107</X>
        <Y units="km">6514.839443562838</Y>
        <Z units="km">693.2798633323968</Z>
        <X_DOT units="km/s">-4.4817171624532595</X_DOT>
        <Y_DOT units="km/s">-1.7888577394229515</Y_DOT>
        <Z_DOT units="km/s">5.965681886783657</Z_DOT>
        <X_DDOT units="km/s**2">0.002167946116009606</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00838962167791389</Y_DDOT>
        <Z_DDOT units="km/s**2">-8.927857425591142E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:20:32.000</EPOCH>
        <X units="km">-1948.2818730510046</X>
        <Y units="km">6392.495913654317</Y>
        <Z units="km">1049.3379480420883</Z>
        <X_DOT units="km/s">-4.341363573532362</X_DOT>
        <Y_DOT units="km/s">-2.287676154133217</Y_DOT>
        <Z_DOT units="km/s">5.898336709292856</Z_DOT>
        <X_DDOT units="km/s**2">0.002508692872237251</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008231257066143482</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0013511733939703572</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:21:32.000</EPOCH>
        <X units="km">-2204.048730157337</X>
        <Y units="km">6240.531262965168</Y>
        <Z units="km">1400.5337075884636</Z>
        <X_DOT units="km/s">-4.180907168036378</X_DOT>
        <Y_DOT units="km/s">-2.775848334296672</Y_DOT>
        <Z_DOT units="km/s">5.803667673051633</Z_DOT>
        <X_DDOT units="km/s**2">0.0028377839217873426</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008034885544563086</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0018032323799991672</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:22:32.000</EPOCH>
        <X units="km">-2449.6035152198447</X>
        <Y units="km">6059.652154260788</Y>
        <Z units="km">1745.2403522772693</Z>
        <X_DOT units="km/s">-4.001092820957357</X_DOT>
        <Y_DOT units="km/s">-3.2511204791342516</Y_DOT>
        <Z_DOT units="km/s">5.682116924543993</Z_DOT>
        <X_DDOT units="km/s**2">0.003153711096144946</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007801422605305076</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0022468876412935638</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:23:32.000</EPOCH>
        <X units="km">-2683.809324725477</X>
        <Y units="km">5850.698729027816</Y>
        <Z units="km">2081.8613339669905</Z>
        <X_DOT units="km/s">-3.802754106729057</X_DOT>
        <Y_DOT units="km/s">-3.71129877789509</Y_DOT>
        <Z_DOT units="km/s">5.534249973892669</Z_DOT>
        <X_DDOT units="km/s**2">0.00345502699749117</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007531951646768375</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002680103630173013</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:24:32.000</EPOCH>
        <X units="km">-2905.581835603736</X>
        <Y units="km">5614.640708742647</Y>
        <Z units="km">2408.837671344849</Z>
        <X_DOT units="km/s">-3.5868094610942274</X_DOT>
        <Y_DOT units="km/s">-4.154259337435289</Y_DOT>
        <Z_DOT units="km/s">5.360753053611679</Z_DOT>
        <X_DDOT units="km/s**2">0.0037403513473260553</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00722771896573811</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0031008932941075954</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:25:32.000</EPOCH>
        <X units="km">-3113.8942724136805</X>
        <Y units="km">5352.572909908568</Y>
        <Z units="km">2724.6551006879135</Z>
        <X_DOT units="km/s">-3.3542579708713824</X_DOT>
        <Y_DOT units="km/s">-4.577957788920479</Y_DOT>
        <Z_DOT units="km/s">5.162429944934776</Z_DOT>
        <X_DDOT units="km/s**2">0.004008377037513178</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0068901280733151</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003507326834277846</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:26:32.000</EPOCH>
        <X units="km">-3307.7821112133024</X>
        <Y units="km">5065.710193316963</Y>
        <Z units="km">3027.8510205878824</Z>
        <X_DOT units="km/s">-3.1061748101273046</X_DOT>
        <Y_DOT units="km/s">-4.980438533804473</Y_DOT>
        <Z_DOT units="km/s">4.9401982861821105</Z_DOT>
        <X_DDOT units="km/s**2">0.004257875862215586</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006520733359064006</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0038975402071501847</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:27:32.000</EPOCH>
        <X units="km">-3486.34749948256</X>
        <Y units="km">4755.381870333753</Y>
        <Z units="km">3317.021200043323</Z>
        <X_DOT units="km/s">-2.8437063425201057</X_DOT>
        <Y_DOT units="km/s">-5.3598435907500015</Y_DOT>
        <Z_DOT units="km/s">4.69508537952047</Z_DOT>
        <X_DDOT units="km/s**2">0.004487703910292548</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006121233129399305</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0042697433380255514</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:28:32.000</EPOCH>
        <X units="km">-3648.7633726931263</X>
        <Y units="km">4423.02559126471</Y>
        <Z units="km">3590.826220359462</Z>
        <X_DOT units="km/s">-2.568064910771051</X_DOT>
        <Y_DOT units="km/s">-5.714421006765142</Y_DOT>
        <Z_DOT units="km/s">4.4282235143046496</Z_DOT>
        <X_DDOT units="km/s**2">0.0046968065988111036</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005693462047781208</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004622228016534821</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:29:32.000</EPOCH>
        <X units="km">-3794.2772494098126</X>
        <Y units="km">4070.180743006095</Y>
        <Z units="km">3847.997622440612</Z>
        <X_DOT units="km/s">-2.2805233353516483</X_DOT>
        <Y_DOT units="km/s">-6.042532797529233</Y_DOT>
        <Z_DOT units="km/s">4.1408448269584985</Z_DOT>
        <X_DDOT units="km/s**2">0.00488422332940019</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005239383005803803</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0049533754450664675</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:30:32.000</EPOCH>
        <X units="km">-3922.2146881658323</X>
        <Y units="km">3698.481385235698</Y>
        <Z units="km">4087.343732309106</Z>
        <X_DOT units="km/s">-1.982409145537103</X_DOT>
        <Y_DOT units="km/s">-6.342662383671209</Y_DOT>
        <Z_DOT units="km/s">3.834275719065113</Z_DOT>
        <X_DDOT units="km/s**2">0.005049091750242793</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004761078455741727</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005261663412121704</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:31:32.000</EPOCH>
        <X units="km">-4031.982390773702</X>
        <Y units="km">3309.6487563372743</Y>
        <Z units="km">4307.755139034975</Z>
        <X_DOT units="km/s">-1.6750985669770326</X_DOT>
        <Y_DOT units="km/s">-6.6134214916418355</Y_DOT>
        <Z_DOT units="km/s">3.5099308569850334</Z_DOT>
        <X_DDOT units="km/s**2">0.005190651607571103</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004260741236590875</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005545673063607769</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:32:32.000</EPOCH>
        <X units="km">-4123.0709382108</X>
        <Y units="km">2905.483382074762</Y>
        <Z units="km">4508.209800707308</Z>
        <X_DOT units="km/s">-1.3600102908705858</X_DOT>
        <Y_DOT units="km/s">-6.85355648978704</Y_DOT>
        <Z_DOT units="km/s">3.1693067779104394</Z_DOT>
        <X_DDOT units="km/s**2">0.0053082481716083835</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003740664927106419</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0058040952461070805</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:33:32.000</EPOCH>
        <X units="km">-4195.05714675042</X>
        <Y units="km">2487.856821734932</Y>
        <Z units="km">4687.777755619054</Z>
        <X_DOT units="km/s">-1.0385990507034766</X_DOT>
        <Y_DOT units="km/s">-7.061954132284092</Y_DOT>
        <Z_DOT units="km/s">2.813975128789492</Z_DOT>
        <X_DDOT units="km/s**2">0.0054013352229989355</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0032032337608140183</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006035736397209678</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:34:32.000</EPOCH>
        <X units="km">-4247.606033591089</X>
        <Y units="km">2058.703088033056</Y>
        <Z units="km">4845.6254174673595</Z>
        <X_DOT units="km/s">-0.7123490333080205</X_DOT>
        <Y_DOT units="km/s">-7.2376466857455934</Y_DOT>
        <Z_DOT units="km/s">2.4455755660170855</Z_DOT>
        <X_DDOT units="km/s**2">0.005469477586894892</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002650912139454807</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006239523959080368</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:35:32.000</EPOCH>
        <X units="km">-4280.472382864811</X>
        <Y units="km">1620.0097785223775</Y>
        <Z units="km">4981.019435087177</Z>
        <X_DOT units="km/s">-0.38276715174308346</X_DOT>
        <Y_DOT units="km/s">-7.379816415528271</Y_DOT>
        <Z_DOT units="km/s">2.065808345185158</Z_DOT>
        <X_DDOT units="km/s**2">0.005512353203034598</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002086233782825747</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006414511292560663</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:36:32.000</EPOCH>
        <X units="km">-4293.501904575192</X>
        <Y units="km">1173.808957555787</Y>
        <Z units="km">5093.330099033986</Z>
        <X_DOT units="km/s">-0.05137620815386459</X_DOT>
        <Y_DOT units="km/s">-7.487799411107221</Y_DOT>
        <Z_DOT units="km/s">1.6764266315116358</Z_DOT>
        <X_DDOT units="km/s**2">0.005529754721364992</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0015117905544907058</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0065598820702957835</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:37:32.000</EPOCH>
        <X units="km">-4286.631980723914</X>
        <Y units="km">722.1678290147509</Y>
        <Z units="km">5182.034279206447</Z>
        <X_DOT units="km/s">0.28029202463955794</X_DOT>
        <Y_DOT units="km/s">-7.561088732290154</Y_DOT>
        <Z_DOT units="km/s">1.279228562820326</Z_DOT>
        <X_DDOT units="km/s**2">0.005521590614038673</X_DDOT>
        <Y_DDOT units="km/s**2">-9.302210043641612E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0066749541286399115</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:38:32.000</EPOCH>
        <X units="km">-4259.8919946247315</X>
        <Y units="km">267.17924103975685</Y>
        <Z units="km">5246.717879647704</Z>
        <X_DOT units="km/s">0.6107037735656323</X_DOT>
        <Y_DOT units="km/s">-7.599336860552326</Y_DOT>
        <Z_DOT units="km/s">0.8760490981192343</Z_DOT>
        <X_DDOT units="km/s**2">0.005487885795966408</X_DDOT>
        <Y_DDOT units="km/s**2">-3.441986707008833E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006759182759444146</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:39:32.000</EPOCH>
        <X units="km">-4213.403241172896</X>
        <Y units="km">-189.04793513837913</Y>
        <Z units="km">5287.07779868023</Z>
        <X_DOT units="km/s">0.9383302580512061</X_DOT>
        <Y_DOT units="km/s">-7.602357442370719</Y_DOT>
        <Z_DOT units="km/s">0.46875168591488725</Z_DOT>
        <X_DDOT units="km/s**2">0.005428781747537225</X_DDOT>
        <Y_DDOT units="km/s**2">2.4357981445021634E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0068121634242856305</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:40:32.000</EPOCH>
        <X units="km">-4147.378417629694</X>
        <Y units="km">-644.3985094595815</Y>
        <Z units="km">5302.923384607688</Z>
        <X_DOT units="km/s">1.2616546750740396</X_DOT>
        <Y_DOT units="km/s">-7.570126314124768</Y_DOT>
        <Z_DOT units="km/s">0.05921978740056642</Z_DOT>
        <X_DDOT units="km/s**2">0.005344536134639336</X_DDOT>
        <Y_DDOT units="km/s**2">8.304067707626207E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0068336338752656</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:41:32.000</EPOCH>
        <X units="km">-4062.120696291025</X>
        <Y units="km">-1096.7607170379983</Y>
        <Z units="km">5294.17737935322</Z>
        <X_DOT units="km/s">1.5791791462500342</X_DOT>
        <Y_DOT units="km/s">-7.502781800909337</Y_DOT>
        <Z_DOT units="km/s">-0.3506517094414141</Z_DOT>
        <X_DDOT units="km/s**2">0.005235521922733144</X_DDOT>
        <Y_DDOT units="km/s**2">0.0014135756190818947</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006823475668202028</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:42:32.000</EPOCH>
        <X units="km">-3958.0223822297476</X>
        <Y units="km">-1544.0359581848734</Y>
        <Z units="km">5260.876344590383</Z>
        <X_DOT units="km/s">1.8894315965439383</X_DOT>
        <Y_DOT units="km/s">-7.400624284470593</Y_DOT>
        <Z_DOT units="km/s">-0.7589651479878388</Z_DOT>
        <X_DDOT units="km/s**2">0.0051022259834483845</X_DDOT>
        <Y_DDOT units="km/s**2">0.0019903930863552645</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0067817150558801284</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:43:32.000</EPOCH>
        <X units="km">-3835.5631611280246</X>
        <Y units="km">-1984.14849052751</Y>
        <Z units="km">5203.170567154096</Z>
        <X_DOT units="km/s">2.190972534154186</X_DOT>
        <Y_DOT units="km/s">-7.264115038423394</Y_DOT>
        <Z_DOT units="km/s">-1.1638287958553097</Z_DOT>
        <X_DDOT units="km/s**2">0.004945247194004546</X_DDOT>
        <Y_DDOT units="km/s**2">0.0025581914162466357</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006708523251010278</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:44:32.000</EPOCH>
        <X units="km">-3695.307944041061</X>
        <Y units="km">-2415.0550292817175</Y>
        <Z units="km">5121.323442787465</Z>
        <X_DOT units="km/s">2.482401701198561</X_DOT>
        <Y_DOT units="km/s">-7.093874331934094</Y_DOT>
        <Z_DOT units="km/s">-1.5633655344389374</Z_DOT>
        <X_DDOT units="km/s**2">0.004765294031688739</X_DDOT>
        <Y_DDOT units="km/s**2">0.003114340534405043</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006604216050685802</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:45:32.000</EPOCH>
        <X units="km">-3537.904317750843</X>
        <Y units="km">-2834.7542118983047</Y>
        <Z units="km">5015.7103395782</Z>
        <X_DOT units="km/s">2.7623645650218704</X_DOT>
        <Y_DOT units="km/s">-6.890678806148709</Y_DOT>
        <Z_DOT units="km/s">-1.9557215066098472</Z_DOT>
        <X_DDOT units="km/s**2">0.0045631816676676784</X_DDOT>
        <Y_DDOT units="km/s**2">0.0036562601162435015</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006469252816437058</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:46:32.000</EPOCH>
        <X units="km">-3364.079611170132</X>
        <Y units="km">-3241.2958836557814</Y>
        <Z units="km">4886.816944757377</Z>
        <X_DOT units="km/s">3.029558620267548</X_DOT>
        <Y_DOT units="km/s">-6.655458130804238</Y_DOT>
        <Z_DOT units="km/s">-2.339074683791667</Z_DOT>
        <X_DDOT units="km/s**2">0.004339828566556822</X_DDOT>
        <Y_DDOT units="km/s**2">0.004181431504131249</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006304234806445382</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:47:32.000</EPOCH>
        <X units="km">-3174.6375900358757</X>
        <Y units="km">-3632.7901613130475</Y>
        <Z units="km">4735.237100864994</Z>
        <X_DOT units="km/s">3.2827394723068597</X_DOT>
        <Y_DOT units="km/s">-6.389290951671288</Y_DOT>
        <Z_DOT units="km/s">-2.7116433135073748</Z_DOT>
        <X_DDOT units="km/s**2">0.004096252600414913</X_DDOT>
        <Y_DDOT units="km/s**2">0.004687409420132305</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006109902859110355</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:48:32.000</EPOCH>
        <X units="km">-2970.4547938781643</X>
        <Y units="km">-4007.416232672989</Y>
        <Z units="km">4561.670139620722</Z>
        <X_DOT units="km/s">3.5207266732097517</X_DOT>
        <Y_DOT units="km/s">-6.093400142725409</Y_DOT>
        <Z_DOT units="km/s">-3.0716942085232435</Z_DOT>
        <X_DDOT units="km/s**2">0.0038335666881666795</X_DDOT>
        <Y_DDOT units="km/s**2">0.0051718334198704845</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005887134429951505</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:49:32.000</EPOCH>
        <X units="km">-2752.476530958827</X>
        <Y units="km">-4363.430850839411</Y>
        <Z units="km">4366.917724165587</Z>
        <X_DOT units="km/s">3.7424092821732136</X_DOT>
        <Y_DOT units="km/s">-5.769147380220574</Y_DOT>
        <Z_DOT units="km/s">-3.4175508389223976</Z_DOT>
        <X_DDOT units="km/s**2">0.0035529739738698633</X_DDOT>
        <Y_DDOT units="km/s**2">0.005632439032790854</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005636939986764026</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:50:32.000</EPOCH>
        <X units="km">-2521.7125485332167</X>
        <Y units="km">-4699.176483078602</Y>
        <Z units="km">4151.880212649668</Z>
        <X_DOT units="km/s">3.946751123201989</X_DOT>
        <Y_DOT units="km/s">-5.418027059124697</Y_DOT>
        <Z_DOT units="km/s">-3.7476011888272667</Z_DOT>
        <X_DDOT units="km/s**2">0.0032557625597211693</X_DDOT>
        <Y_DDOT units="km/s**2">0.006067068534051825</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005360458771026296</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:51:32.000</EPOCH>
        <X units="km">-2279.2323973907896</X>
        <Y units="km">-5013.0890755232185</Y>
        <Z units="km">3917.5525584213506</Z>
        <X_DOT units="km/s">4.132795713865974</X_DOT>
        <Y_DOT units="km/s">-5.041659575656334</Y_DOT>
        <Z_DOT units="km/s">-4.0603053400658755</Z_DOT>
        <X_DDOT units="km/s**2">0.0029432998122217026</X_DDOT>
        <Y_DDOT units="km/s**2">0.006473681293548368</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0050589539367596244</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:52:32.000</EPOCH>
        <X units="km">-2026.1605111659421</X>
        <Y units="km">-5303.705396478229</Y>
        <Z units="km">3665.0197643138604</Z>
        <X_DOT units="km/s">4.29967084014035</X_DOT>
        <Y_DOT units="km/s">-4.641784002915741</Y_DOT>
        <Z_DOT units="km/s">-4.354202745847687</Z_DOT>
        <X_DDOT units="km/s**2">0.002617026262477621</X_DDOT>
        <Y_DDOT units="km/s**2">0.006850363648159682</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004733807081349921</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:53:32.000</EPOCH>
        <X units="km">-1763.6710223710254</X>
        <Y units="km">-5569.669922804633</Y>
        <Z units="km">3395.451910712779</Z>
        <X_DOT units="km/s">4.4465927536698615</X_DOT>
        <Y_DOT units="km/s">-4.220250189811321</Y_DOT>
        <Z_DOT units="km/s">-4.627919158486569</Z_DOT>
        <X_DDOT units="km/s**2">0.0022784491241746737</X_DDOT>
        <Y_DDOT units="km/s**2">0.007195338244258223</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0043865121862354025</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:54:32.000</EPOCH>
        <X units="km">-1492.9823384789588</X>
        <Y units="km">-5809.741235763438</Y>
        <Z units="km">3110.0987792116393</Z>
        <X_DOT units="km/s">4.572869969287605</X_DOT>
        <Y_DOT units="km/s">-3.779010316622808</Y_DOT>
        <Z_DOT units="km/s">-4.880173176386281</Z_DOT>
        <X_DDOT units="km/s**2">0.0019291354553116907</X_DDOT>
        <Y_DDOT units="km/s**2">0.007506972798831646</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004018668988818274</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:55:32.000</EPOCH>
        <X units="km">-1215.3515026647392</X>
        <Y units="km">-6022.797894794796</Y>
        <Z units="km">2810.2840957093745</Z>
        <X_DOT units="km/s">4.677906642259138</X_DOT>
        <Y_DOT units="km/s">-3.320109943592415</Y_DOT>
        <Z_DOT units="km/s">-5.109782376889643</Z_DOT>
        <X_DDOT units="km/s**2">0.0015707049922833707</X_DDOT>
        <Y_DDOT units="km/s**2">0.0077837882292704575</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0036319758104441423</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:56:32.000</EPOCH>
        <X units="km">-932.0683649936547</X>
        <Y units="km">-6207.843759979565</Y>
        <Z units="km">2497.3994187602093</Z>
        <X_DOT units="km/s">4.761205506511825</X_DOT>
        <Y_DOT units="km/s">-2.845678591870663</Y_DOT>
        <Z_DOT units="km/s">-5.315669003188195</Z_DOT>
        <X_DDOT units="km/s**2">0.0012048226873390487</X_DDOT>
        <Y_DDOT units="km/s**2">0.008024466103975584</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003228221868779054</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:57:32.000</EPOCH>
        <X units="km">-644.4495909114343</X>
        <Y units="km">-6364.012736374625</Y>
        <Z units="km">2172.897700841995</Z>
        <X_DOT units="km/s">4.82237035704146</X_DOT>
        <Y_DOT units="km/s">-2.357919898941547</Y_DOT>
        <Z_DOT units="km/s">-5.496865175292425</Z_DOT>
        <X_DDOT units="km/s**2">8.331909827846636E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008227855368446958</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00280927910636828</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:58:32.000</EPOCH>
        <X units="km">-353.8325348385739</X>
        <Y units="km">-6490.572916020719</Y>
        <Z units="km">1838.2865519496704</Z>
        <X_DOT units="km/s">4.861108061757563</X_DOT>
        <Y_DOT units="km/s">-1.859101393286515</Y_DOT>
        <Z_DOT units="km/s">-5.652517597071887</Z_DOT>
        <X_DDOT units="km/s**2">4.575418575102612E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.00839297830443082</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002377093570547181</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T04:59:32.000</EPOCH>
        <X units="km">-61.56900748998261</X>
        <Y units="km">-6586.930096181708</Y>
        <Z units="km">1495.1212365345716</Z>
        <X_DOT units="km/s">4.877230090226297</X_DOT>
        <Y_DOT units="km/s">-1.3515439354942966</Y_DOT>
        <Z_DOT units="km/s">-5.78189173358386</Z_DOT>
        <X_DDOT units="km/s**2">7.962868348635503E-5</X_DDOT>
        <Y_DDOT units="km/s**2">0.008519035683025065</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0019336763831560794</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:00:32.000</EPOCH>
        <X units="km">230.98103377527838</X>
        <Y units="km">-6652.630655274644</Y>
        <Z units="km">1144.9974362861562</Z>
        <X_DOT units="km/s">4.870653549085902</X_DOT>
        <Y_DOT units="km/s">-0.8376108752601331</Y_DOT>
        <Z_DOT units="km/s">-5.884375435311227</Z_DOT>
        <X_DDOT units="km/s**2">-2.987820682488816E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008605411076360028</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0014810943416509199</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:01:32.000</EPOCH>
        <X units="km">522.4558417281385</X>
        <Y units="km">-6687.363770978013</Y>
        <Z units="km">789.5438125787016</Z>
        <X_DOT units="km/s">4.841401716332046</X_DOT>
        <Y_DOT units="km/s">-0.31969697571972944</Y_DOT>
        <Z_DOT units="km/s">-5.95948198851559</Z_DOT>
        <X_DDOT units="km/s**2">-6.759192309216515E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008651674296571137</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0010214601961611146</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:02:32.000</EPOCH>
        <X units="km">811.4982529281864</X>
        <Y units="km">-6690.962968145882</Y>
        <Z units="km">430.414403571556</Z>
        <X_DOT units="km/s">4.7896040691860176</X_DOT>
        <Y_DOT units="km/s">0.19978284169145225</Y_DOT>
        <Z_DOT units="km/s">-6.006852573668131</Z_DOT>
        <X_DDOT units="km/s**2">-0.0010500154120525172</X_DDOT>
        <Y_DDOT units="km/s**2">0.008657583935239308</Y_DDOT>
        <Z_DDOT units="km/s**2">-5.569226497885269E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:03:32.000</EPOCH>
        <X units="km">1096.7620477880719</X>
        <Y units="km">-6663.406987392588</Y>
        <Z units="km">69.28089194672378</Z>
        <X_DOT units="km/s">4.71549580285245</X_DOT>
        <Y_DOT units="km/s">0.7184048771962283</Y_DOT>
        <Z_DOT units="km/s">-6.026258116834428</Z_DOT>
        <X_DDOT units="km/s**2">-0.0014193154863941886</X_DDOT>
        <Y_DDOT units="km/s**2">0.008623088981267358</Y_DDOT>
        <Z_DDOT units="km/s**2">-8.965613192898168E-5</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:04:32.000</EPOCH>
        <X units="km">1376.9182664823825</X>
        <Y units="km">-6604.819968528701</Y>
        <Z units="km">-292.1752199156724</Z>
        <X_DOT units="km/s">4.619416840128701</X_DOT>
        <Y_DOT units="km/s">1.2337481016227392</Y_DOT>
        <Z_DOT units="km/s">-6.017600521943721</Z_DOT>
        <X_DDOT units="km/s**2">-0.0017820850671016455</X_DDOT>
        <Y_DDOT units="km/s**2">0.008548329500253861</Y_DDOT>
        <Z_DDOT units="km/s**2">3.781496034031452E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:05:32.000</EPOCH>
        <X units="km">1650.6614502183177</X>
        <Y units="km">-6515.470946405989</Y>
        <Z units="km">-652.2704898941141</Z>
        <X_DOT units="km/s">4.501810334527517</X_DOT>
        <Y_DOT units="km/s">1.7434056176554147</Y_DOT>
        <Z_DOT units="km/s">-5.9809132750500575</Z_DOT>
        <X_DDOT units="km/s**2">-0.0021366189098781423</X_DDOT>
        <Y_DDOT units="km/s**2">0.008433636363780994</Y_DDOT>
        <Z_DDOT units="km/s**2">8.443000003900973E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:06:32.000</EPOCH>
        <X units="km">1916.7157776270012</X>
        <Y units="km">-6395.772660147773</Y>
        <Z units="km">-1009.3274333492221</Z>
        <X_DOT units="km/s">4.363220672299443</X_DOT>
        <Y_DOT units="km/s">2.2449960761762577</Y_DOT>
        <Z_DOT units="km/s">-5.916361414971629</Z_DOT>
        <X_DDOT units="km/s**2">-0.0024812492045804386</X_DDOT>
        <Y_DDOT units="km/s**2">0.008279530022607886</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0013066062899839788</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:07:32.000</EPOCH>
        <X units="km">2173.8410664392713</X>
        <Y units="km">-6246.2796801812065</Y>
        <Z units="km">-1361.6823995121729</Z>
        <X_DOT units="km/s">4.204290981471948</X_DOT>
        <Y_DOT units="km/s">2.736174990293818</Y_DOT>
        <Z_DOT units="km/s">-5.824240868053946</Z_DOT>
        <X_DDOT units="km/s**2">-0.002814353708839486</X_DDOT>
        <Y_DDOT units="km/s**2">0.008086718323507111</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001762896087709728</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:08:32.000</EPOCH>
        <X units="km">2420.8386111782984</X>
        <Y units="km">-6067.685860929275</Y>
        <Z units="km">-1707.6933889029335</Z>
        <X_DOT units="km/s">4.025760158738177</X_DOT>
        <Y_DOT units="km/s">3.2146458898167802</Y_DOT>
        <Z_DOT units="km/s">-5.704977148218612</Z_DOT>
        <X_DDOT units="km/s**2">-0.0031343636786684416</X_DDOT>
        <Y_DDOT units="km/s**2">0.007856093375348944</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00221102394342361</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:09:32.000</EPOCH>
        <X units="km">2656.556828332356</X>
        <Y units="km">-5860.821130441031</Y>
        <Z units="km">-2045.7477738167706</Z>
        <X_DOT units="km/s">3.828459427708608</X_DOT>
        <Y_DOT units="km/s">3.6781712594438276</Y_DOT>
        <Z_DOT units="km/s">-5.55912342690776</Z_DOT>
        <X_DDOT units="km/s**2">-0.003439771551793598</X_DDOT>
        <Y_DDOT units="km/s**2">0.007588727475970144</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002648881785426515</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:10:32.000</EPOCH>
        <X units="km">2879.8966813604916</X>
        <Y units="km">-5626.647631618192</Y>
        <Z units="km">-2374.2698842971954</Z>
        <X_DOT units="km/s">3.613308444663376</X_DOT>
        <Y_DOT units="km/s">4.124583204811173</Y_DOT>
        <Z_DOT units="km/s">-5.387357980989444</Z_DOT>
        <X_DDOT units="km/s**2">-0.003729138340554694</X_DDOT>
        <Y_DDOT units="km/s**2">0.0072858681173056175</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0030744092014350737</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:11:32.000</EPOCH>
        <X units="km">3089.8168589292404</X>
        <Y units="km">-5366.255233012616</Y>
        <Z units="km">-2691.7284226010365</Z>
        <X_DOT units="km/s">3.381310970490122</X_DOT>
        <Y_DOT units="km/s">4.551793791765509</Y_DOT>
        <Z_DOT units="km/s">-5.190481030124932</Z_DOT>
        <X_DDOT units="km/s**2">-0.004001100692677178</X_DDOT>
        <Y_DDOT units="km/s**2">0.006948932092153172</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003485603499457925</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:12:32.000</EPOCH>
        <X units="km">3285.33868097365</X>
        <Y units="km">-5080.856430401472</Y>
        <Z units="km">-2996.6436699533792</Z>
        <X_DOT units="km/s">3.133550129941962</X_DOT>
        <Y_DOT units="km/s">4.957805005806572</Y_DOT>
        <Z_DOT units="km/s">-4.969410978488576</Z_DOT>
        <X_DDOT units="km/s**2">-0.004254377580010531</X_DDOT>
        <Y_DDOT units="km/s**2">0.006579498731724739</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0038805294926098324</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:13:32.000</EPOCH>
        <X units="km">3465.5507085144313</X>
        <Y units="km">-4771.780663474514</Y>
        <Z units="km">-3287.5944503833207</Z>
        <X_DOT units="km/s">2.871183281682719</X_DOT>
        <Y_DOT units="km/s">5.340718280561884</Y_DOT>
        <Z_DOT units="km/s">-4.725180079048539</Z_DOT>
        <X_DDOT units="km/s**2">-0.004487776577441233</X_DDOT>
        <Y_DDOT units="km/s**2">0.0061793023087541804</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004257328953319689</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:14:32.000</EPOCH>
        <X units="km">3629.613034637739</X>
        <Y units="km">-4440.468074970303</Y>
        <Z units="km">-3563.2248176211638</Z>
        <X_DOT units="km/s">2.5954365247829765</X_DOT>
        <Y_DOT units="km/s">5.69874354640559</Y_DOT>
        <Z_DOT units="km/s">-4.4589295418358255</Z_DOT>
        <X_DDOT units="km/s**2">-0.004700199696609637</X_DDOT>
        <Y_DDOT units="km/s**2">0.005750223646324127</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0046142296842413884</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:15:32.000</EPOCH>
        <X units="km">3776.76123564605</X>
        <Y units="km">-4088.462742455952</Y>
        <Z units="km">-3822.2504324169636</Z>
        <X_DOT units="km/s">2.3075988693728275</X_DOT>
        <Y_DOT units="km/s">6.030207752898102</Y_DOT>
        <Z_DOT units="km/s">-4.171904110724489</Z_DOT>
        <X_DDOT units="km/s**2">-0.004890648741765329</X_DDOT>
        <Y_DDOT units="km/s**2">0.005294280977687026</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004949554155444075</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:16:32.000</EPOCH>
        <X units="km">3906.3099631080136</X>
        <Y units="km">-3717.405415639914</Y>
        <Z units="km">-4063.4645992009478</Z>
        <X_DOT units="km/s">2.0090161010293657</X_DOT>
        <Y_DOT units="km/s">6.333562821584942</Y_DOT>
        <Z_DOT units="km/s">-3.865446136193235</Z_DOT>
        <X_DDOT units="km/s**2">-0.00505823015806063</X_DDOT>
        <Y_DDOT units="km/s**2">0.004813620107137358</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0052617276601205675</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:17:32.000</EPOCH>
        <X units="km">4017.6561593612864</X>
        <Y units="km">-3329.02579462245</Y>
        <Z units="km">-4285.743932738562</Z>
        <X_DOT units="km/s">1.7010843701643816</X_DOT>
        <Y_DOT units="km/s">6.607392988830588</Y_DOT>
        <Z_DOT units="km/s">-3.54098917431539</Z_DOT>
        <X_DDOT units="km/s**2">-0.005202159345778054</X_DDOT>
        <Y_DDOT units="km/s**2">0.004310503926394878</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005549285944084351</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:18:32.000</EPOCH>
        <X units="km">4110.281880944068</X>
        <Y units="km">-2925.1343868074155</Y>
        <Z units="km">-4488.0536273263115</Z>
        <X_DOT units="km/s">1.38524353916699</X_DOT>
        <Y_DOT units="km/s">6.850421501752253</Y_DOT>
        <Z_DOT units="km/s">-3.200051144808381</Z_DOT>
        <X_DDOT units="km/s**2">-0.005321764417383891</X_DDOT>
        <Y_DDOT units="km/s**2">0.0037873013449389705</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005810882267697415</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:19:32.000</EPOCH>
        <X units="km">4183.756716435933</X>
        <Y units="km">-2507.6139823070316</Y>
        <Z units="km">-4669.452303117061</Z>
        <X_DOT units="km/s">1.0629703213357486</X_DOT>
        <Y_DOT units="km/s">7.061516633933464</Y_DOT>
        <Z_DOT units="km/s">-2.844227083345988</Z_DOT>
        <X_DDOT units="km/s**2">-0.0054164893778626474</X_DDOT>
        <Y_DDOT units="km/s**2">0.0032464756962533293</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006045293862549366</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:20:32.000</EPOCH>
        <X units="km">4237.73978726333</X>
        <Y units="km">-2078.410789558434</Y>
        <Z units="km">-4829.09640634045</Z>
        <X_DOT units="km/s">0.7357712466983389</X_DOT>
        <Y_DOT units="km/s">7.23969699140732</Y_DOT>
        <Z_DOT units="km/s">-2.475181525481253</Z_DOT>
        <X_DDOT units="km/s**2">-0.00548589671247922</X_DDOT>
        <Y_DDOT units="km/s**2">0.0026905726849696826</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006251427749153137</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:21:32.000</EPOCH>
        <X units="km">4271.981322157607</X>
        <Y units="km">-1639.525274521184</Y>
        <Z units="km">-4966.244142484012</Z>
        <X_DOT units="km/s">0.40517549065360564</X_DOT>
        <Y_DOT units="km/s">7.3841360833775695</Y_DOT>
        <Z_DOT units="km/s">-2.0946405614265684</Z_DOT>
        <X_DDOT units="km/s**2">-0.005529669369901881</X_DDOT>
        <Y_DDOT units="km/s**2">0.002122207942407593</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006428325886096963</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:22:32.000</EPOCH>
        <X units="km">4286.3237981286375</X>
        <Y units="km">-1193.0027482356725</Y>
        <Z units="km">-5080.258923905273</Z>
        <X_DOT units="km/s">0.07272760198093191</X_DOT>
        <Y_DOT units="km/s">7.494166136256567</Y_DOT>
        <Z_DOT units="km/s">-1.704383602582438</Z_DOT>
        <X_DDOT units="km/s**2">-0.005547612132459653</X_DDOT>
        <Y_DDOT units="km/s**2">0.0015440542599836743</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006575169625448698</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:23:32.000</EPOCH>
        <X units="km">4280.702643022532</X>
        <Y units="km">-740.9237486804614</Y>
        <Z units="km">-5170.612315841785</Z>
        <X_DOT units="km/s">-0.2600198328610855</X_DOT>
        <Y_DOT units="km/s">7.56928113381368</Y_DOT>
        <Z_DOT units="km/s">-1.3062349020834294</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055396523691657595</X_DDOT>
        <Y_DDOT units="km/s**2">9.588285713886454E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006691283453705623</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:24:32.000</EPOCH>
        <X units="km">4255.146496952662</X>
        <Y units="km">-285.394263771168</Y>
        <Z units="km">-5236.886467356475</Z>
        <X_DOT units="km/s">-0.5915135520776557</X_DOT>
        <Y_DOT units="km/s">7.609139070510404</Y_DOT>
        <Z_DOT units="km/s">-0.9020548727351453</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055058401709761765</X_DDOT>
        <Y_DDOT units="km/s**2">3.6927875530555406E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006776138002172659</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:25:32.000</EPOCH>
        <X units="km">4209.777032116095</X>
        <Y units="km">171.46415701024196</Y>
        <Z units="km">-5278.776016384323</Z>
        <X_DOT units="km/s">-0.9202069705351378</X_DOT>
        <Y_DOT units="km/s">7.6135634094172735</Y_DOT>
        <Z_DOT units="km/s">-0.49373124654445744</Z_DOT>
        <X_DDOT units="km/s**2">-0.00544634787153229</X_DDOT>
        <Y_DDOT units="km/s**2">-2.218296692324812E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006829352315288513</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:26:32.000</EPOCH>
        <X units="km">4144.808332718697</X>
        <Y units="km">627.5243544809318</Y>
        <Z units="km">-5296.089460716534</Z>
        <X_DOT units="km/s">-1.2445674847319699</X_DOT>
        <Y_DOT units="km/s">7.5825437404298714</Y_DOT>
        <Z_DOT units="km/s">-0.08317012059418481</Z_DOT>
        <X_DDOT units="km/s**2">-0.005361468960324477</X_DDOT>
        <Y_DDOT units="km/s**2">-8.117268829630855E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006850695370057881</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:27:32.000</EPOCH>
        <X units="km">4060.545838918349</X>
        <Y units="km">1080.663527114074</Y>
        <Z units="km">-5288.7499894528555</Z>
        <X_DOT units="km/s">-1.5630836945857438</X_DOT>
        <Y_DOT units="km/s">7.516235638794445</Y_DOT>
        <Z_DOT units="km/s">0.32771306571366937</Z_DOT>
        <X_DDOT units="km/s**2">-0.005251616398775913</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0013976520708514058</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0068400868443428626</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:28:32.000</EPOCH>
        <X units="km">3957.384860844216</X>
        <Y units="km">1528.773166012339</Y>
        <Z units="km">-5256.795772155561</Z>
        <X_DOT units="km/s">-1.8742725066124193</X_DOT>
        <Y_DOT units="km/s">7.414959728187401</Y_DOT>
        <Z_DOT units="km/s">0.7370025770235337</Z_DOT>
        <X_DDOT units="km/s**2">-0.0051173203531525106</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0019768666209834954</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006797597136276273</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:29:32.000</EPOCH>
        <X units="km">3835.8086708484175</X>
        <Y units="km">1969.7689100022583</Y>
        <Z units="km">-5200.379705633175</Z>
        <X_DOT units="km/s">-2.1766860840053814</X_DOT>
        <Y_DOT units="km/s">7.279199956737661</Y_DOT>
        <Z_DOT units="km/s">1.142791407245738</Z_DOT>
        <X_DDOT units="km/s**2">-0.004959225361428434</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00254666714971365</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0067234466414430125</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:30:32.000</EPOCH>
        <X units="km">3696.3861841833927</X>
        <Y units="km">2401.6002739787305</Y>
        <Z units="km">-5119.768620952845</Z>
        <X_DOT units="km/s">-2.468918610241508</X_DOT>
        <Y_DOT units="km/s">7.109601098409222</Y_DOT>
        <Z_DOT units="km/s">1.5431902394012682</Z_DOT>
        <X_DDOT units="km/s**2">-0.004778086954252707</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0031043982870427736</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00661800429869626</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:31:32.000</EPOCH>
        <X units="km">3539.7692402625325</X>
        <Y units="km">2822.260204491517</Y>
        <Z units="km">-5015.341955911955</Z>
        <X_DOT units="km/s">-2.749612834135074</X_DOT>
        <Y_DOT units="km/s">6.906965496047492</Y_DOT>
        <Z_DOT units="km/s">1.9363362966371764</Z_DOT>
        <X_DDOT units="km/s**2">-0.00457476775295031</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003647465158769831</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006481785419499004</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:32:32.000</EPOCH>
        <X units="km">3366.6894985436757</X>
        <Y units="km">3229.794417655971</Y>
        <Z units="km">-4887.589900777716</Z>
        <X_DOT units="km/s">-3.017466365713689</X_DOT>
        <Y_DOT units="km/s">6.672249066114458</Y_DOT>
        <Z_DOT units="km/s">2.3204020419662865</Z_DOT>
        <X_DDOT units="km/s**2">-0.0043502330700345366</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00417334550488772</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006315448819479012</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:33:32.000</EPOCH>
        <X units="km">3177.954964865284</X>
        <Y units="km">3622.3104757790147</Y>
        <Z units="km">-4737.111027614506</Z>
        <X_DOT units="km/s">-3.271237693889042</X_DOT>
        <Y_DOT units="km/s">6.406556588673279</Y_DOT>
        <Z_DOT units="km/s">2.693603685513974</Z_DOT>
        <X_DDOT units="km/s**2">-0.004105546039992318</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004679601376946398</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0061197932744308445</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:34:32.000</EPOCH>
        <X units="km">2974.4461657554857</X>
        <Y units="km">3997.986560606108</Y>
        <Z units="km">-4564.609415949623</Z>
        <X_DOT units="km/s">-3.5097518986229135</X_DOT>
        <Y_DOT units="km/s">6.11113630951497</Y_DOT>
        <Z_DOT units="km/s">3.0542094594885163</Z_DOT>
        <X_DDOT units="km/s**2">-0.0038418623101226434</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005163890360633984</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00589575332627129</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:35:32.000</EPOCH>
        <X units="km">2757.1119898176007</X>
        <Y units="km">4355.07990280265</Y>
        <Z units="km">-4370.891289867564</Z>
        <X_DOT units="km/s">-3.7319060321292072</X_DOT>
        <Y_DOT units="km/s">5.787373884433263</Y_DOT>
        <Z_DOT units="km/s">3.400547622712476</Z_DOT>
        <X_DDOT units="km/s**2">-0.003560424322954322</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00562397627358398</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005644394467438081</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:36:32.000</EPOCH>
        <X units="km">2526.9652167654203</X>
        <Y units="km">4691.934829171858</Y>
        <Z units="km">-4156.861183859518</Z>
        <X_DOT units="km/s">-3.9366741455902456</X_DOT>
        <Y_DOT units="km/s">5.436785698535489</Y_DOT>
        <Z_DOT units="km/s">3.7310141583445384</Z_DOT>
        <X_DDOT units="km/s**2">-0.0032625552232416056</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006057739292358797</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005366907734903785</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:37:32.000</EPOCH>
        <X units="km">2285.077756032925</X>
        <Y units="km">5006.99039116423</Y>
        <Z units="km">-3923.5176568796855</Z>
        <X_DOT units="km/s">-4.123111939882471</X_DOT>
        <Y_DOT units="km/s">5.061011596118937</Y_DOT>
        <Z_DOT units="km/s">4.044080130363716</Z_DOT>
        <X_DDOT units="km/s**2">-0.002949652423737736</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006463185466637715</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005064603747351087</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:38:32.000</EPOCH>
        <X units="km">2032.5756181109623</X>
        <Y units="km">5298.7875404392025</Y>
        <Z units="km">-3671.948576063754</Z>
        <X_DOT units="km/s">-4.290361020888423</X_DOT>
        <Y_DOT units="km/s">4.661807059035199</Y_DOT>
        <Z_DOT units="km/s">4.338298666464583</Z_DOT>
        <X_DDOT units="km/s**2">-0.0026231808648813915</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006838455582808846</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004738906221118054</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:39:32.000</EPOCH>
        <X units="km">1770.6336428654333</X>
        <Y units="km">5565.975819579825</Y>
        <Z units="km">-3403.3259934410903</Z>
        <X_DOT units="km/s">-4.437652742101266</X_DOT>
        <Y_DOT units="km/s">4.241034873607143</Y_DOT>
        <Z_DOT units="km/s">4.612311537202373</Z_DOT>
        <X_DDOT units="km/s**2">-0.002284666004209818</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007181833343383694</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004391345002275772</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:40:32.000</EPOCH>
        <X units="km">1500.4700100640412</X>
        <Y units="km">5807.319538523629</Y>
        <Z units="km">-3118.9006407133243</Z>
        <X_DOT units="km/s">-4.564311619391412</X_DOT>
        <Y_DOT units="km/s">3.8006563280505263</Y_DOT>
        <Z_DOT units="km/s">4.8648553035139495</Z_DOT>
        <X_DDOT units="km/s**2">-0.00193568657174472</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007491752832881445</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004023548653649608</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:41:32.000</EPOCH>
        <X units="km">1223.3405581814372</X>
        <Y units="km">6021.703409839858</Y>
        <Z units="km">-2819.9960687742323</Z>
        <X_DOT units="km/s">-4.669758304986467</X_DOT>
        <Y_DOT units="km/s">3.342721983987891</Y_DOT>
        <Z_DOT units="km/s">5.094767007104992</Z_DOT>
        <X_DDOT units="km/s**2">-0.001577867127798511</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00776680524502755</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0036372366367501403</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:42:32.000</EPOCH>
        <X units="km">940.5329382636746</X>
        <Y units="km">6208.137618641533</Y>
        <Z units="km">-2508.0024601036534</Z>
        <X_DOT units="km/s">-4.753512109903343</X_DOT>
        <Y_DOT units="km/s">2.8693620670268327</Y_DOT>
        <Z_DOT units="km/s">5.300989380619532</Z_DOT>
        <X_DDOT units="km/s**2">-0.0012128704596336855</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008005744850245763</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0032342111294517495</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:43:32.000</EPOCH>
        <X units="km">653.3606302130386</X>
        <Y units="km">6365.762305654524</Y>
        <Z units="km">-2184.3701434792606</Z>
        <X_DOT units="km/s">-4.815193066251895</X_DOT>
        <Y_DOT units="km/s">2.3827765225142845</Y_DOT>
        <Z_DOT units="km/s">5.482575556977661</Z_DOT>
        <X_DDOT units="km/s**2">-8.423898531953367E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008207494186462093</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0028163485208617177</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:44:32.000</EPOCH>
        <X units="km">363.1568493043709</X>
        <Y units="km">6493.851444760563</Y>
        <Z units="km">-1850.6028416122335</Z>
        <X_DOT units="km/s">-4.854523522991611</X_DOT>
        <Y_DOT units="km/s">1.8852247834794158</Y_DOT>
        <Z_DOT units="km/s">5.638693259765522</Z_DOT>
        <X_DDOT units="km/s**2">-4.681412757451859E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008371148460157487</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0023855906251789094</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:45:32.000</EPOCH>
        <X units="km">71.26837106487865</X>
        <Y units="km">6591.816099173181</Y>
        <Z units="km">-1508.2506833244227</Z>
        <X_DOT units="km/s">-4.871329270856924</X_DOT>
        <Y_DOT units="km/s">1.3790152984474489</Y_DOT>
        <Z_DOT units="km/s">5.768628459074613</Z_DOT>
        <X_DDOT units="km/s**2">-9.185550467378053E-5</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00849597914838121</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0019439356564670079</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:46:32.000</EPOCH>
        <X units="km">-220.95069715689226</X>
        <Y units="km">6659.207043281146</Y>
        <Z units="km">-1158.9030127450246</Z>
        <X_DOT units="km/s">-4.865540194263167</X_DOT>
        <Y_DOT units="km/s">0.8664948672542296</Y_DOT>
        <Z_DOT units="km/s">5.871788479701567</Z_DOT>
        <X_DDOT units="km/s**2">2.847297629240144E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008581436796051414</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0014934290061846213</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:47:32.000</EPOCH>
        <X units="km">-512.1451695373808</X>
        <Y units="km">6695.716740089676</Y>
        <Z units="km">-804.1810287153405</Z>
        <X_DOT units="km/s">-4.837190450056516</X_DOT>
        <Y_DOT units="km/s">0.35003783322833476</Y_DOT>
        <Z_DOT units="km/s">5.947704551122719</Z_DOT>
        <X_DDOT units="km/s**2">6.598777861355142E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008627153006308669</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0010361538650461234</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:48:32.000</EPOCH>
        <X units="km">-800.9650316961782</X>
        <Y units="km">6701.180667093828</Y>
        <Z units="km">-445.7302881507239</Z>
        <X_DOT units="km/s">-4.786418174970886</X_DOT>
        <Y_DOT units="km/s">-0.1679648198571025</Y_DOT>
        <Z_DOT units="km/s">5.996033791140031</Z_DOT>
        <X_DDOT units="km/s**2">0.0010318606087148159</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00863294162494508</Y_DDOT>
        <Z_DDOT units="km/s**2">5.742217303542626E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:49:32.000</EPOCH>
        <X units="km">-1086.0716590133602</X>
        <Y units="km">6675.5779863189955</Y>
        <Z units="km">-85.21310752079313</Z>
        <X_DOT units="km/s">-4.713464725597183</X_DOT>
        <Y_DOT units="km/s">-0.6851164178157599</Y_DOT>
        <Z_DOT units="km/s">6.016560617546974</Z_DOT>
        <X_DDOT units="km/s**2">0.0013989668082940517</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008598799122999521</Y_DDOT>
        <Z_DDOT units="km/s**2">1.0976283937054227E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:50:32.000</EPOCH>
        <X units="km">-1366.1439754577887</X>
        <Y units="km">6619.031557148995</Y>
        <Z units="km">275.69910312385974</Z>
        <X_DOT units="km/s">-4.618673456551237</X_DOT>
        <Y_DOT units="km/s">-1.1990255451473504</Y_DOT>
        <Z_DOT units="km/s">6.009197584576455</Z_DOT>
        <X_DDOT units="km/s**2">0.0017595091355041763</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00852490418448867</Y_DDOT>
        <Z_DDOT units="km/s**2">-3.550834314034771E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:51:32.000</EPOCH>
        <X units="km">-1639.8845254346434</X>
        <Y units="km">6531.807293423022</Y>
        <Z units="km">635.3335390278163</Z>
        <X_DOT units="km/s">-4.502488044342874</X_DOT>
        <Y_DOT units="km/s">-1.7073169457900055</Y_DOT>
        <Z_DOT units="km/s">5.97398564326211</Z_DOT>
        <X_DDOT units="km/s**2">0.0021118320132905324</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008411616508936367</Y_DDOT>
        <Z_DDOT units="km/s**2">-8.18178161953505E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:52:32.000</EPOCH>
        <X units="km">-1906.0254316631215</X>
        <Y units="km">6414.312869108732</Y>
        <Z units="km">992.0236979765582</Z>
        <X_DOT units="km/s">-4.365450366197615</X_DOT>
        <Y_DOT units="km/s">-2.207642328766698</Y_DOT>
        <Z_DOT units="km/s">5.911093827163197</Z_DOT>
        <X_DDOT units="km/s**2">0.002454318867841563</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008259474840876597</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0012773924412778524</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:53:32.000</EPOCH>
        <X units="km">-2163.334212701191</X>
        <Y units="km">6267.095779640897</Y>
        <Z units="km">1344.1170415338586</Z>
        <X_DOT units="km/s">-4.208197944762926</X_DOT>
        <Y_DOT units="km/s">-2.6976910327683057</Y_DOT>
        <Z_DOT units="km/s">5.8208183671684885</Z_DOT>
        <X_DDOT units="km/s**2">0.002785399263701184</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008069194240847379</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0017306168394304164</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:54:32.000</EPOCH>
        <X units="km">-2410.619434439015</X>
        <Y units="km">6090.8407687449535</Y>
        <Z units="km">1689.9825861825743</Z>
        <X_DOT units="km/s">-4.0314609712418</X_DOT>
        <Y_DOT units="km/s">-3.1752005046535547</Y_DOT>
        <Z_DOT units="km/s">5.703581241302164</Z_DOT>
        <X_DDOT units="km/s**2">0.0031035558167949963</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007841662614575893</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0021757707627748195</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:55:32.000</EPOCH>
        <X units="km">-2646.7361706814927</X>
        <Y units="km">5886.36663323488</Y>
        <Z units="km">2028.01839070025</Z>
        <X_DOT units="km/s">-3.8360589210380884</X_DOT>
        <Y_DOT units="km/s">-3.637966547909179</Y_DOT>
        <Z_DOT units="km/s">5.559928167603278</Z_DOT>
        <X_DDOT units="km/s**2">0.0034073308602575194</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0075779365190928915</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002610811657145073</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:56:32.000</EPOCH>
        <X units="km">-2870.591248830205</X>
        <Y units="km">5654.6224208771155</Y>
        <Z units="km">2356.658906648541</Z>
        <X_DOT units="km/s">-3.6228967774701273</X_DOT>
        <Y_DOT units="km/s">-4.083853298296422</Y_DOT>
        <Z_DOT units="km/s">5.3905260502380985</Z_DOT>
        <X_DDOT units="km/s**2">0.0036953328390969707</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007279236266422964</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003033744024628227</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:57:32.000</EPOCH>
        <X units="km">-3081.1482576508683</X>
        <Y units="km">5396.683038940533</Y>
        <Z units="km">2674.3821595260865</Z>
        <X_DOT units="km/s">-3.392960880512853</X_DOT>
        <Y_DOT units="km/s">-4.510802885202978</Y_DOT>
        <Z_DOT units="km/s">5.196159891030828</Z_DOT>
        <X_DDOT units="km/s**2">0.003966242410869086</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006946940347292176</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0034426282207111985</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:58:32.000</EPOCH>
        <X units="km">-3277.4322951703502</X>
        <Y units="km">5113.744293499827</Y>
        <Z units="km">2979.7167289247345</Z>
        <X_DOT units="km/s">-3.147314418864704</X_DOT>
        <Y_DOT units="km/s">-4.916844738617375</Y_DOT>
        <Z_DOT units="km/s">4.977729180562888</Z_DOT>
        <X_DDOT units="km/s**2">0.004218818230650382</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006582579198994585</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0038355889995610724</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T05:59:32.000</EPOCH>
        <X units="km">-3458.534435883497</X>
        <Y units="km">4807.117381920327</Y>
        <Z units="km">3271.248496935414</Z>
        <X_DOT units="km/s">-2.887092584905094</X_DOT>
        <Y_DOT units="km/s">-5.300104503140194</Y_DOT>
        <Z_DOT units="km/s">4.7362437848941585</Z_DOT>
        <X_DDOT units="km/s**2">0.004451902399703431</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006187828343180931</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004210823776231322</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:00:32.000</EPOCH>
        <X units="km">-3623.6158976604156</X>
        <Y units="km">4478.222863220057</Y>
        <Z units="km">3547.6271350687543</Z>
        <X_DOT units="km/s">-2.613497413311969</X_DOT>
        <Y_DOT units="km/s">-5.658812522039447</Y_DOT>
        <Z_DOT units="km/s">4.472819345801399</Z_DOT>
        <X_DDOT units="km/s**2">0.004664425558313539</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005764500920893465</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004566610575603586</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:01:32.000</EPOCH>
        <X units="km">-3771.911890025705</X>
        <Y units="km">4128.584133173945</Y>
        <Z units="km">3807.5723010832785</Z>
        <X_DOT units="km/s">-2.327792325247641</X_DOT>
        <Y_DOT units="km/s">-5.991311856043016</Y_DOT>
        <Z_DOT units="km/s">4.188672214209902</Z_DOT>
        <X_DDOT units="km/s**2">0.004855411604351642</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005314539653686933</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004901315638887218</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:02:32.000</EPOCH>
        <X units="km">-3902.7351268277193</X>
        <Y units="km">3759.8204330916055</Y>
        <Z units="km">4049.8795183457387</Z>
        <X_DOT units="km/s">-2.031296401096419</X_DOT>
        <Y_DOT units="km/s">-6.296065803335018</Y_DOT>
        <Z_DOT units="km/s">3.885113938215412</Z_DOT>
        <X_DDOT units="km/s**2">0.00502398202018589</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004840008261163657</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00521340065950785</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:03:32.000</EPOCH>
        <X units="km">-4015.478987726182</X>
        <Y units="km">3373.639423155419</Y>
        <Z units="km">4273.425711683049</Z>
        <X_DOT units="km/s">-1.7253784057472499</X_DOT>
        <Y_DOT units="km/s">-6.571664889088341</Y_DOT>
        <Z_DOT units="km/s">3.563545328752256</Z_DOT>
        <X_DDOT units="km/s**2">0.00516935979163387</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00434308236672056</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005501429621231304</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:04:32.000</EPOCH>
        <X units="km">-4109.620314394259</X>
        <Y units="km">2971.8293530487813</Y>
        <Z units="km">4477.174375116003</Z>
        <X_DOT units="km/s">-1.4114505913617093</X_DOT>
        <Y_DOT units="km/s">-6.816833294816083</Y_DOT>
        <Z_DOT units="km/s">3.225450127562995</Z_DOT>
        <X_DDOT units="km/s**2">0.005290872903723238</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0038260399247741082</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00576407521239266</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:05:32.000</EPOCH>
        <X units="km">-4184.721828854781</X>
        <Y units="km">2556.250864325581</Y>
        <Z units="km">4660.180348391414</Z>
        <X_DOT units="km/s">-1.0909623034481117</X_DOT>
        <Y_DOT units="km/s">-7.030434699865734</Y_DOT>
        <Z_DOT units="km/s">2.872388303660724</Z_DOT>
        <X_DDOT units="km/s**2">0.00538795739912331</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0032912512041995334</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006000124791146756</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:06:32.000</EPOCH>
        <X units="km">-4240.434162943997</X>
        <Y units="km">2128.8284605701215</Y>
        <Z units="km">4821.594180844689</Z>
        <X_DOT units="km/s">-0.7653934168780376</X_DOT>
        <Y_DOT units="km/s">-7.211477509507793</Y_DOT>
        <Z_DOT units="km/s">2.505989005948821</Z_DOT>
        <X_DDOT units="km/s**2">0.005460159986231076</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00274116836420469</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006208485877732627</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:07:32.000</EPOCH>
        <X units="km">-4276.497489517425</X>
        <Y units="km">1691.541682862796</Y>
        <Z units="km">4960.666062827712</Z>
        <X_DOT units="km/s">-0.4362476292274237</X_DOT>
        <Y_DOT units="km/s">-7.359119446289021</Y_DOT>
        <Z_DOT units="km/s">2.127943201069408</Z_DOT>
        <X_DDOT units="km/s**2">0.0055071401850550206</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002178314660355501</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006388191150866302</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:08:32.000</EPOCH>
        <X units="km">-4292.7427476757775</X>
        <Y units="km">1246.4160293979833</Y>
        <Z units="km">5076.749306721544</Z>
        <X_DOT units="km/s">-0.10504563949994082</X_DOT>
        <Y_DOT units="km/s">-7.472671483628774</Y_DOT>
        <Z_DOT units="km/s">1.7399960268900458</Z_DOT>
        <X_DDOT units="km/s**2">0.005528672000248093</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0016052733199826725</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006538402926554829</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:09:32.000</EPOCH>
        <X units="km">-4289.092455990855</X>
        <Y units="km">795.5136592905995</Y>
        <Z units="km">5169.303361416278</Z>
        <X_DOT units="km/s">0.2266817591082645</X_DOT>
        <Y_DOT units="km/s">-7.551601103036192</Y_DOT>
        <Z_DOT units="km/s">1.3439388933036445</Z_DOT>
        <X_DDOT units="km/s**2">0.005524645111909175</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0010246761277244339</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006658417098874726</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:10:32.000</EPOCH>
        <X units="km">-4265.561109446919</X>
        <Y units="km">340.9239216507272</Y>
        <Z units="km">5237.896346076991</Z>
        <X_DOT units="km/s">0.557400643220364</X_DOT>
        <Y_DOT units="km/s">-7.595534858817292</Y_DOT>
        <Z_DOT units="km/s">0.9416013632043218</Z_DOT>
        <X_DDOT units="km/s**2">0.00549506557611014</X_DDOT>
        <Y_DDOT units="km/s**2">-4.3919176349071E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006747666523594306</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:11:32.000</EPOCH>
        <X units="km">-4222.255157577673</X>
        <Y units="km">-115.24624810364294</Y>
        <Z units="km">5282.207091020114</Z>
        <X_DOT units="km/s">0.8855809504447792</X_DOT>
        <Y_DOT units="km/s">-7.6042602367241345</Y_DOT>
        <Z_DOT units="km/s">0.5348428476064169</Z_DOT>
        <X_DDOT units="km/s**2">0.00544005602852322</X_DDOT>
        <Y_DDOT units="km/s**2">1.484860633388597E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006805723826955488</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:12:32.000</EPOCH>
        <X units="km">-4159.372563067316</X>
        <Y units="km">-570.8820219924178</Y>
        <Z units="km">5302.026675593398</Z>
        <X_DOT units="km/s">1.2097034677198564</X_DOT>
        <Y_DOT units="km/s">-7.5777267956722</Y_DOT>
        <Z_DOT units="km/s">0.1255441498892485</Z_DOT>
        <X_DDOT units="km/s**2">0.005359855386029395</X_DDOT>
        <Y_DDOT units="km/s**2">7.356506381594581E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006832303623480646</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:13:32.000</EPOCH>
        <X units="km">-4077.2019418908985</X>
        <Y units="km">-1023.8704200045568</Y>
        <Z units="km">5297.259455079736</Z>
        <X_DOT units="km/s">1.528266786602439</X_DOT>
        <Y_DOT units="km/s">-7.516046584416267</Y_DOT>
        <Z_DOT units="km/s">-0.2844011049315001</Z_DOT>
        <X_DDOT units="km/s**2">0.005254818042790544</X_DDOT>
        <Y_DDOT units="km/s**2">0.0013195943770261862</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006827264128346347</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:14:32.000</EPOCH>
        <X units="km">-3976.121287888757</X>
        <Y units="km">-1472.1100537395816</Y>
        <Z units="km">5267.923570824072</Z>
        <X_DOT units="km/s">1.8397941951047385</X_DOT>
        <Y_DOT units="km/s">-7.419493827926226</Y_DOT>
        <Z_DOT units="km/s">-0.6930951191907372</Z_DOT>
        <X_DDOT units="km/s**2">0.0051254125589718594</X_DDOT>
        <Y_DDOT units="km/s**2">0.0018976210259501244</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0067906081516799525</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:15:32.000</EPOCH>
        <X units="km">-3856.5962864954945</X>
        <Y units="km">-1913.5208292574266</Y>
        <Z units="km">5214.150940007148</Z>
        <X_DOT units="km/s">2.1428404756295296</X_DOT>
        <Y_DOT units="km/s">-7.288503881139115</Y_DOT>
        <Z_DOT units="km/s">-1.0986446124045344</Z_DOT>
        <X_DDOT units="km/s**2">0.004972219842110741</X_DDOT>
        <Y_DDOT units="km/s**2">0.0024670578740228458</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006722483464097015</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:16:32.000</EPOCH>
        <X units="km">-3719.178224170188</X>
        <Y units="km">-2346.0535651838763</Y>
        <Z units="km">5136.186723752758</Z>
        <X_DOT units="km/s">2.435998578609464</X_DOT>
        <Y_DOT units="km/s">-7.123671450776961</Y_DOT>
        <Z_DOT units="km/s">-1.4991695139501087</Z_DOT>
        <X_DDOT units="km/s**2">0.004795930823046093</X_DDOT>
        <Y_DDOT units="km/s**2">0.00302526792952842</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006623182524914352</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:17:32.000</EPOCH>
        <X units="km">-3564.5015018930458</X>
        <Y units="km">-2767.699482254076</Y>
        <Z units="km">5034.388274548717</Z>
        <X_DOT units="km/s">2.717906141632529</X_DOT>
        <Y_DOT units="km/s">-6.925748089004824</Y_DOT>
        <Z_DOT units="km/s">-1.8928116201561704</Z_DOT>
        <X_DDOT units="km/s**2">0.00459734363034691</X_DDOT>
        <Y_DDOT units="km/s**2">0.003569662007071026</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006493141566751451</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:18:32.000</EPOCH>
        <X units="km">-3393.2807628990768</X>
        <Y units="km">-3176.4995207953207</Y>
        <Z units="km">4909.223566278331</Z>
        <X_DOT units="km/s">2.987251824134085</X_DOT>
        <Y_DOT units="km/s">-6.695638965852644</Y_DOT>
        <Z_DOT units="km/s">-2.2777431770579932</Z_DOT>
        <X_DDOT units="km/s**2">0.004377360269309406</X_DDOT>
        <Y_DDOT units="km/s**2">0.0040977106727620805</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006332939032673654</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:19:32.000</EPOCH>
        <X units="km">-3206.3076466015414</X>
        <Y units="km">-3570.5534431636206</Y>
        <Z units="km">4761.269112488797</Z>
        <X_DOT units="km/s">3.2427814281678478</X_DOT>
        <Y_DOT units="km/s">-6.434398930526019</Y_DOT>
        <Z_DOT units="km/s">-2.652175349919938</Z_DOT>
        <X_DDOT units="km/s**2">0.004136982813820991</X_DDOT>
        <Y_DDOT units="km/s**2">0.004606955993712522</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006143293364634115</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:20:32.000</EPOCH>
        <X units="km">-3004.4471824115967</X>
        <Y units="km">-3948.028678851314</Y>
        <Z units="km">4591.207380857888</Z>
        <X_DOT units="km/s">3.483303776334046</X_DOT>
        <Y_DOT units="km/s">-6.143227874976064</Y_DOT>
        <Z_DOT units="km/s">-3.014366540633981</Z_DOT>
        <X_DDOT units="km/s**2">0.0038773091217108244</X_DDOT>
        <Y_DDOT units="km/s**2">0.005095023037482388</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0059250601447343445</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:21:32.000</EPOCH>
        <X units="km">-2788.6338388747813</X>
        <Y units="km">-4307.168870884623</Y>
        <Z units="km">4399.823714148946</Z>
        <X_DOT units="km/s">3.707696318652699</X_DOT>
        <Y_DOT units="km/s">-5.823465416370461</Y_DOT>
        <Z_DOT units="km/s">-3.3626305142819044</Z_DOT>
        <X_DDOT units="km/s**2">0.0035995280866078657</X_DDOT>
        <Y_DDOT units="km/s**2">0.005559631066790788</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005679228593737801</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:22:32.000</EPOCH>
        <X units="km">-2559.8672452130454</X>
        <Y units="km">-4646.3020832265465</Y>
        <Z units="km">4188.002770257306</Z>
        <X_DOT units="km/s">3.9149104410246145</X_DOT>
        <Y_DOT units="km/s">-5.476584918393816</Y_DOT>
        <Z_DOT units="km/s">-3.6953442965053434</Z_DOT>
        <X_DDOT units="km/s**2">0.0033049144417961417</X_DDOT>
        <Y_DDOT units="km/s**2">0.005998604374706524</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005406917434327225</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:23:32.000</EPOCH>
        <X units="km">-2319.2076039731023</X>
        <Y units="km">-4963.848630194607</Y>
        <Z units="km">3956.7244962372583</Z>
        <X_DOT units="km/s">4.103976448927434</X_DOT>
        <Y_DOT units="km/s">-5.104186874587371</Y_DOT>
        <Z_DOT units="km/s">-4.010955803872224</Z_DOT>
        <X_DDOT units="km/s**2">0.0029948231340768986</X_DDOT>
        <Y_DDOT units="km/s**2">0.006409882705755023</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005109370129780557</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:24:32.000</EPOCH>
        <X units="km">-2067.7708150289322</X>
        <Y units="km">-5258.328490393925</Y>
        <Z units="km">3707.059653446065</Z>
        <X_DOT units="km/s">4.274008201151301</X_DOT>
        <Y_DOT units="km/s">-4.707991680197266</Y_DOT>
        <Z_DOT units="km/s">-4.307991170167221</Z_DOT>
        <X_DDOT units="km/s**2">0.0026706832881987557</X_DDOT>
        <Y_DDOT units="km/s**2">0.006791531208915894</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0047879495120332054</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:25:32.000</EPOCH>
        <X units="km">-1806.7233326596695</X>
        <Y units="km">-5528.368269350525</Y>
        <Z units="km">3440.1649131388976</Z>
        <X_DOT units="km/s">4.424207369689033</X_DOT>
        <Y_DOT units="km/s">-4.289831822217619</Y_DOT>
        <Z_DOT units="km/s">-4.585061732472633</Z_DOT>
        <X_DDOT units="km/s**2">0.0023339917849805247</X_DDOT>
        <Y_DDOT units="km/s**2">0.007141749869370665</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0044441318164771286</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:26:32.000</EPOCH>
        <X units="km">-1537.276778813809</X>
        <Y units="km">-5772.707676906387</Y>
        <Z units="km">3157.2775439830684</Z>
        <X_DOT units="km/s">4.5538673033600325</X_DOT>
        <Y_DOT units="km/s">-3.851643520467049</Y_DOT>
        <Z_DOT units="km/s">-4.840870642050607</Z_DOT>
        <X_DDOT units="km/s**2">0.0019863064788017653</X_DDOT>
        <Y_DDOT units="km/s**2">0.007458882367113815</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004079500144292793</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:27:32.000</EPOCH>
        <X units="km">-1260.6823369683736</X>
        <Y units="km">-5990.205487500179</Y>
        <Z units="km">2859.7097150199434</Z>
        <X_DOT units="km/s">4.662376474363187</X_DOT>
        <Y_DOT units="km/s">-3.395457855603631</Y_DOT>
        <Z_DOT units="km/s">-5.074219066389483</Z_DOT>
        <X_DDOT units="km/s**2">0.0016292390826500704</X_DDOT>
        <Y_DDOT units="km/s**2">0.007741424312177892</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003695737376592966</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:28:32.000</EPOCH>
        <X units="km">-978.224952187714</X>
        <Y units="km">-6179.8449537013275</Y>
        <Z units="km">2548.84243957532</Z>
        <X_DOT units="km/s">4.749221488719257</X_DOT>
        <Y_DOT units="km/s">-2.9233914229390177</Y_DOT>
        <Z_DOT units="km/s">-5.284011950338573</Z_DOT>
        <X_DDOT units="km/s**2">0.001264447751363618</X_DDOT>
        <Y_DDOT units="km/s**2">0.007988030808259303</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0032946185681457913</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:29:32.000</EPOCH>
        <X units="km">-691.2173640722679</X>
        <Y units="km">-6340.738645782219</Y>
        <Z units="km">2226.1191874914007</Z>
        <X_DOT units="km/s">4.813989643472884</X_DOT>
        <Y_DOT units="km/s">-2.43763655373399</Y_DOT>
        <Z_DOT units="km/s">-5.469263306025915</Z_DOT>
        <X_DDOT units="km/s**2">8.936293960651047E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008197523298972878</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0028780028519059236</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:30:32.000</EPOCH>
        <X units="km">-400.99400025482066</X>
        <Y units="km">-6472.132692694794</Y>
        <Z units="km">1893.0391948137333</Z>
        <X_DOT units="km/s">4.85637101557184</X_DOT>
        <Y_DOT units="km/s">-1.9404511483207085</Y_DOT>
        <Z_DOT units="km/s">-5.629101003229448</Z_DOT>
        <X_DDOT units="km/s**2">5.18511765020761E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008368895653813225</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0024478248889823603</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:31:32.000</EPOCH>
        <X units="km">-108.90475894198627</X>
        <Y units="km">-6573.410402554018</Y>
        <Z units="km">1551.1505017018728</Z>
        <X_DOT units="km/s">4.876160069518651</X_DOT>
        <Y_DOT units="km/s">-1.434148167876533</Y_DOT>
        <Z_DOT units="km/s">-5.762771034049551</Z_DOT>
        <X_DDOT units="km/s**2">1.4084532824607438E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008501319454157864</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0020060859019727846</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:32:32.000</EPOCH>
        <X units="km">183.69129029558496</X>
        <Y units="km">-6644.095243609451</Y>
        <Z units="km">1202.042750831265</Z>
        <X_DOT units="km/s">4.8732567731873155</X_DOT>
        <Y_DOT units="km/s">-0.9210848339462524</Y_DOT>
        <Z_DOT units="km/s">-5.869641228102398</Z_DOT>
        <X_DDOT units="km/s**2">-2.3760499491037306E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008594148443301567</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0015548443327591905</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:33:32.000</EPOCH>
        <X units="km">475.4322577155607</X>
        <Y units="km">-6683.853169694318</Y>
        <Z units="km">847.3397799054042</Z>
        <X_DOT units="km/s">4.847667213603867</X_DOT>
        <Y_DOT units="km/s">-0.40365158685160146</Y_DOT>
        <Z_DOT units="km/s">-5.949204397009825</Z_DOT>
        <X_DDOT units="km/s**2">-6.150682242690012E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008646922108550203</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0010962061688517303</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:34:32.000</EPOCH>
        <X units="km">764.9598063933994</X>
        <Y units="km">-6692.4942772649165</Y>
        <Z units="km">488.69204308884946</Z>
        <X_DOT units="km/s">4.799503706991105</X_DOT>
        <Y_DOT units="km/s">0.11573914408628497</Y_DOT>
        <Z_DOT units="km/s">-6.001080889691418</Z_DOT>
        <X_DDOT units="km/s**2">-9.897757810011295E-4</X_DDOT>
        <Y_DDOT units="km/s**2">0.008659368367805302</Y_DDOT>
        <Z_DDOT units="km/s**2">-6.323149851464892E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:35:32.000</EPOCH>
        <X units="km">1050.925516557678</X>
        <Y units="km">-6669.973784365409</Y>
        <Z units="km">127.76889719654001</Z>
        <X_DOT units="km/s">4.728984399959955</X_DOT>
        <Y_DOT units="km/s">0.6346643040707164</Y_DOT>
        <Z_DOT units="km/s">-6.025020542853506</Z_DOT>
        <X_DDOT units="km/s**2">-0.001359969979870107</X_DDOT>
        <Y_DDOT units="km/s**2">0.008631405337810849</Y_DDOT>
        <Z_DDOT units="km/s**2">-1.653417504958523E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:36:32.000</EPOCH>
        <X units="km">1331.9972107129765</X>
        <Y units="km">-6616.392325157725</Y>
        <Z units="km">-233.74921068021905</Z>
        <X_DOT units="km/s">4.6364323613765</X_DOT>
        <Y_DOT units="km/s">1.1507016544406286</Y_DOT>
        <Z_DOT units="km/s">-6.020904014102765</Z_DOT>
        <X_DDOT units="km/s**2">-0.0017239125069798817</X_DDOT>
        <Y_DDOT units="km/s**2">0.008563142166281101</Y_DDOT>
        <Z_DDOT units="km/s**2">3.0252554926343383E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:37:32.000</EPOCH>
        <X units="km">1606.8652090438584</X>
        <Y units="km">-6531.99555702462</Y>
        <Z units="km">-594.1786167699366</Z>
        <X_DOT units="km/s">4.522274167127382</X_DOT>
        <Y_DOT units="km/s">1.6614412358006108</Y_DOT>
        <Z_DOT units="km/s">-5.988743488270381</Z_DOT>
        <X_DDOT units="km/s**2">-0.002079892837847097</X_DDOT>
        <Y_DDOT units="km/s**2">0.00845487891544346</Y_DDOT>
        <Z_DDOT units="km/s**2">7.690924182477306E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:38:32.000</EPOCH>
        <X units="km">1874.2484848083272</X>
        <Y units="km">-6417.173080667249</Y>
        <Z units="km">-951.8403376305777</Z>
        <X_DOT units="km/s">4.38703798272839</X_DOT>
        <Y_DOT units="km/s">2.164496795518345</Y_DOT>
        <Z_DOT units="km/s">-5.928682750796617</Z_DOT>
        <X_DDOT units="km/s**2">-0.0024262365502994605</X_DDOT>
        <Y_DDOT units="km/s**2">0.00830710549007322</Y_DDOT>
        <Z_DDOT units="km/s**2">0.001232168432268926</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:39:32.000</EPOCH>
        <X units="km">2132.9006898084385</X>
        <Y units="km">-6272.456677056614</Y>
        <Z units="km">-1305.067952495915</Z>
        <X_DOT units="km/s">4.231351151451797</X_DOT>
        <Y_DOT units="km/s">2.657517122194832</Y_DOT>
        <Z_DOT units="km/s">-5.840996625373498</Z_DOT>
        <X_DDOT units="km/s**2">-0.0027613134867223933</X_DDOT>
        <Y_DDOT units="km/s**2">0.008120499608818605</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0016895778390131275</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:40:32.000</EPOCH>
        <X units="km">2381.616020567006</X>
        <Y units="km">-6098.517868540841</Y>
        <Z units="km">-1652.215432814437</Z>
        <X_DOT units="km/s">4.055937298367992</X_DOT>
        <Y_DOT units="km/s">3.138197229813846</Y_DOT>
        <Z_DOT units="km/s">-5.726089776451885</Z_DOT>
        <X_DDOT units="km/s**2">-0.00308354572053455</X_DDOT>
        <Y_DDOT units="km/s**2">0.007895923823465698</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0021391701194734044</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:41:32.000</EPOCH>
        <X units="km">2619.234896544814</X>
        <Y units="km">-5896.164814835632</Y>
        <Z units="km">-1991.664880977455</Z>
        <X_DOT units="km/s">3.861612963384215</X_DOT>
        <Y_DOT units="km/s">3.604289334735284</Y_DOT>
        <Z_DOT units="km/s">-5.584494880664026</Z_DOT>
        <X_DDOT units="km/s**2">-0.003391415282480929</X_DDOT>
        <Y_DDOT units="km/s**2">0.007634421596718279</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002578830453060105</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:42:32.000</EPOCH>
        <X units="km">2844.6494225964384</X>
        <Y units="km">-5666.338558013051</Y>
        <Z units="km">-2321.834140578939</Z>
        <X_DOT units="km/s">3.6492837789983756</X_DOT>
        <Y_DOT units="km/s">4.053613569508711</Y_DOT>
        <Z_DOT units="km/s">-5.416870174668572</Z_DOT>
        <X_DDOT units="km/s**2">-0.0036834716033866764</X_DDOT>
        <Y_DDOT units="km/s**2">0.007337212455011578</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0030064900288451235</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:43:32.000</EPOCH>
        <X units="km">3056.8086088835134</X>
        <Y units="km">-5410.108633931686</Y>
        <Z units="km">-2641.184241103952</Z>
        <X_DOT units="km/s">3.4199402110466934</X_DOT>
        <Y_DOT units="km/s">4.484068378652806</Y_DOT>
        <Z_DOT units="km/s">-5.223996390365518</Z_DOT>
        <X_DDOT units="km/s**2">-0.003958338631415705</X_DDOT>
        <Y_DDOT units="km/s**2">0.007005686238782609</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0034201361458696886</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:44:32.000</EPOCH>
        <X units="km">3254.7233226353123</X>
        <Y units="km">-5128.668070798791</Y>
        <Z units="km">-2948.2266407013212</Z>
        <X_DOT units="km/s">3.174652883191027</X_DOT>
        <Y_DOT units="km/s">4.893640543066098</Y_DOT>
        <Z_DOT units="km/s">-5.006773091827695</Z_DOT>
        <X_DDOT units="km/s**2">-0.004214721583615935</X_DDOT>
        <Y_DDOT units="km/s**2">0.006641396478424904</Y_DDOT>
        <Z_DDOT units="km/s**2">0.003817822046358831</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:45:32.000</EPOCH>
        <X units="km">3437.470947462497</X>
        <Y units="km">-4823.327798700846</Y>
        <Z units="km">-3241.5302316573843</Z>
        <X_DOT units="km/s">2.914567508244445</X_DOT>
        <Y_DOT units="km/s">5.280414781598517</Y_DOT>
        <Z_DOT units="km/s">-4.766214431626383</Z_DOT>
        <X_DDOT units="km/s**2">-0.004451413293596499</X_DDOT>
        <Y_DDOT units="km/s**2">0.006246052929802901</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004197676427038965</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:46:32.000</EPOCH>
        <X units="km">3604.1997273832662</X>
        <Y units="km">-4495.510496962742</Y>
        <Z units="km">-3519.7280743461597</Z>
        <X_DOT units="km/s">2.64089945165307</X_DOT>
        <Y_DOT units="km/s">5.642582880510265</Y_DOT>
        <Z_DOT units="km/s">-4.503444347465303</Z_DOT>
        <X_DDOT units="km/s**2">-0.004667300119554782</X_DDOT>
        <Y_DDOT units="km/s**2">0.005821513308633241</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004557912575539479</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:47:32.000</EPOCH>
        <X units="km">3754.1327743027864</X>
        <Y units="km">-4146.743909078682</Y>
        <Z units="km">-3781.5238267799064</Z>
        <X_DOT units="km/s">2.354927954521028</X_DOT>
        <Y_DOT units="km/s">5.978452304058737</Y_DOT>
        <Z_DOT units="km/s">-4.2196912231546815</Z_DOT>
        <X_DDOT units="km/s**2">-0.004861367379531742</X_DDOT>
        <Y_DDOT units="km/s**2">0.005369774268202575</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0048968370810603574</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:48:32.000</EPOCH>
        <X units="km">3886.571719388179</X>
        <Y units="km">-3778.653657679966</Y>
        <Z units="km">-4025.697838416366</Z>
        <X_DOT units="km/s">2.0579900454657256</X_DOT>
        <Y_DOT units="km/s">6.286454242269913</Y_DOT>
        <Z_DOT units="km/s">-3.9162820409297114</Z_DOT>
        <X_DDOT units="km/s**2">-0.0050327042836991204</X_DDOT>
        <Y_DDOT units="km/s**2">0.00489296166972957</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005212858071088334</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:49:32.000</EPOCH>
        <X units="km">4000.8999905908295</X>
        <Y units="km">-3392.955594550523</Y>
        <Z units="km">-4251.112878583862</Z>
        <X_DOT units="km/s">1.7514741723092053</X_DOT>
        <Y_DOT units="km/s">6.565151055044483</Y_DOT>
        <Z_DOT units="km/s">-3.5946360549238126</Z_DOT>
        <X_DDOT units="km/s**2">-0.005180508336642812</X_DDOT>
        <Y_DDOT units="km/s**2">0.00439332019914653</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0055044929289175</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:50:32.000</EPOCH>
        <X units="km">4096.585700475003</X>
        <Y units="km">-2991.447723052154</Y>
        <Z units="km">-4456.719471753962</Z>
        <X_DOT units="km/s">1.4368135861329727</X_DOT>
        <Y_DOT units="km/s">6.813243075099812</Y_DOT>
        <Z_DOT units="km/s">-3.256258018223369</Z_DOT>
        <X_DDOT units="km/s**2">-0.005304089185973112</X_DDOT>
        <Y_DDOT units="km/s**2">0.0038732023881265397</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005770375450049793</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:51:32.000</EPOCH>
        <X units="km">4173.184130503777</X>
        <Y units="km">-2576.001732465405</Y>
        <Z units="km">-4641.560813910101</Z>
        <X_DOT units="km/s">1.1154795115387224</X_DOT>
        <Y_DOT units="km/s">7.029574735828239</Y_DOT>
        <Z_DOT units="km/s">-2.9027309983388756</Z_DOT>
        <X_DDOT units="km/s**2">-0.005402871897130269</X_DDOT>
        <Y_DDOT units="km/s**2">0.0033350571007793265</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006009262399181188</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:52:32.000</EPOCH>
        <X units="km">4230.339799997883</X>
        <Y units="km">-2148.554185674761</Y>
        <Z units="km">-4804.777246417222</Z>
        <X_DOT units="km/s">0.788974138055772</X_DOT>
        <Y_DOT units="km/s">7.213139993933471</Y_DOT>
        <Z_DOT units="km/s">-2.535708818109328</Z_DOT>
        <X_DDOT units="km/s**2">-0.005476399637927734</X_DDOT>
        <Y_DDOT units="km/s**2">0.0027814175505483664</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00622003943338449</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:53:32.000</EPOCH>
        <X units="km">4267.788110106965</X>
        <Y units="km">-1711.097403317062</Y>
        <Z units="km">-4945.610266078184</Z>
        <X_DOT units="km/s">0.45882346851040856</X_DOT>
        <Y_DOT units="km/s">7.363087020659381</Y_DOT>
        <Z_DOT units="km/s">-2.156908160996641</Z_DOT>
        <X_DDOT units="km/s**2">-0.0055243357601488675</X_DDOT>
        <Y_DDOT units="km/s**2">0.002214888914437085</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006401726361239219</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:54:32.000</EPOCH>
        <X units="km">4285.35655530216</X>
        <Y units="km">-1265.670088961075</Y>
        <Z units="km">-5063.406052451829</Z>
        <X_DOT units="km/s">0.12657006081863928</X_DOT>
        <Y_DOT units="km/s">7.478722139517795</Y_DOT>
        <Z_DOT units="km/s">-1.7681003814128398</Z_DOT>
        <X_DDOT units="km/s**2">-0.005546465269347321</X_DDOT>
        <Y_DDOT units="km/s**2">0.0016381356137539313</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006553481711989515</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:55:32.000</EPOCH>
        <X units="km">4282.965497100175</X>
        <Y units="km">-814.347741086417</Y>
        <Z units="km">-5157.618495990137</Z>
        <X_DOT units="km/s">-0.20623429992073783</X_DOT>
        <Y_DOT units="km/s">7.559512992621203</Y_DOT>
        <Z_DOT units="km/s">-1.3711030621443603</Z_DOT>
        <X_DDOT units="km/s**2">-0.005542695677858983</X_DDOT>
        <Y_DDOT units="km/s**2">0.0010538683320820454</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0066746065932880546</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:56:32.000</EPOCH>
        <X units="km">4260.628496948396</X>
        <Y units="km">-359.2328985757838</Y>
        <Z units="km">-5227.81171311162</Z>
        <X_DOT units="km/s">-0.5380359619717574</X_DOT>
        <Y_DOT units="km/s">7.605090922000582</Y_DOT>
        <Z_DOT units="km/s">-0.9677713620874222</Z_DOT>
        <X_DDOT units="km/s**2">-0.005513057239876673</X_DDOT>
        <Y_DDOT units="km/s**2">4.648308421430282E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006764547820661861</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:57:32.000</EPOCH>
        <X units="km">4218.452207423953</X>
        <Y units="km">97.5547328781704</Y>
        <Z units="km">-5273.662036948642</Z>
        <X_DOT units="km/s">-0.8672867631300942</X_DOT>
        <Y_DOT units="km/s">7.615252556603795</Y_DOT>
        <Z_DOT units="km/s">-0.559989198381076</Z_DOT>
        <X_DDOT units="km/s**2">-0.0054577025712305</X_DDOT>
        <Y_DDOT units="km/s**2">-1.2621328636315792E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006822900306468421</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:58:32.000</EPOCH>
        <X units="km">4156.635823113635</X>
        <Y units="km">553.8882256209247</Y>
        <Z units="km">-5294.959475170632</Z>
        <X_DOT units="km/s">-1.1924513457694517</X_DOT>
        <Y_DOT units="km/s">7.589960599993631</Y_DOT>
        <Z_DOT units="km/s">-0.14966030761952812</Z_DOT>
        <X_DDOT units="km/s**2">-0.005376905660221715</X_DDOT>
        <Y_DDOT units="km/s**2">-7.16494025988645E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006849408700751422</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T06:59:32.000</EPOCH>
        <X units="km">4075.47009473266</X>
        <Y units="km">1007.6433981392939</Y>
        <Z units="km">-5291.608628977014</Z>
        <X_DOT units="km/s">-1.5120143945091196</X_DOT>
        <Y_DOT units="km/s">7.529343818064825</Y_DOT>
        <Z_DOT units="km/s">0.2613007688577579</Z_DOT>
        <X_DDOT units="km/s**2">-0.005271060279442895</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0013032482065417547</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006843968281010703</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:00:32.000</EPOCH>
        <X units="km">3975.3359121957237</X>
        <Y units="km">1456.7087585070242</Y>
        <Z units="km">-5263.629070056225</Z>
        <X_DOT units="km/s">-1.8244877609463073</X_DOT>
        <Y_DOT units="km/s">7.433696230344573</Y_DOT>
        <Z_DOT units="km/s">0.670977730557121</Z_DOT>
        <X_DDOT units="km/s**2">-0.005140677811950906</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00188373273573137</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006806625092427059</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:01:32.000</EPOCH>
        <X units="km">3856.7024644611874</X>
        <Y units="km">1898.9953755984852</Y>
        <Z units="km">-5211.155175004247</Z>
        <X_DOT units="km/s">-2.128417440796909</X_DOT>
        <Y_DOT units="km/s">7.303475512602401</Y_DOT>
        <Z_DOT units="km/s">1.0774615494864714</Z_DOT>
        <X_DDOT units="km/s**2">-0.004986384508414256</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002455237656959755</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006737575344489079</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:02:32.000</EPOCH>
        <X units="km">3720.1249860166295</X>
        <Y units="km">2332.446631083118</Y>
        <Z units="km">-5134.435419371683</Z>
        <X_DOT units="km/s">-2.4223903698791824</X_DOT>
        <Y_DOT units="km/s">7.139300622543788</Y_DOT>
        <Z_DOT units="km/s">1.4788594435457192</Z_DOT>
        <X_DDOT units="km/s**2">-0.004808918194907124</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003015098977864098</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006637164074218473</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:03:32.000</EPOCH>
        <X units="km">3566.242101851074</X>
        <Y units="km">2755.0478060363503</Y>
        <Z units="km">-5033.831136147513</Z>
        <X_DOT units="km/s">-2.7050410066400494</X_DOT>
        <Y_DOT units="km/s">6.941948664273247</Y_DOT>
        <Z_DOT units="km/s">1.873303748054962</Z_DOT>
        <X_DDOT units="km/s**2">-0.00460912445384895</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0035607112057069543</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0065058830902480986</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:04:32.000</EPOCH>
        <X units="km">3395.772784654975</X>
        <Y units="km">3164.8354570581378</Y>
        <Z units="km">-4909.814746075461</Z>
        <X_DOT units="km/s">-2.9750576703531366</X_DOT>
        <Y_DOT units="km/s">6.712351010961899</Y_DOT>
        <Z_DOT units="km/s">2.258960642795972</Z_DOT>
        <X_DDOT units="km/s**2">-0.004387952303171949</X_DDOT>
        <Y_DDOT units="km/s**2">-0.004089539528590544</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006344368215842917</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:05:32.000</EPOCH>
        <X units="km">3209.512939794634</X>
        <Y units="km">3559.906538064289</Y>
        <Z units="km">-4762.967469721515</Z>
        <X_DOT units="km/s">-3.231188605693645</X_DOT>
        <Y_DOT units="km/s">6.451588708721456</Y_DOT>
        <Z_DOT units="km/s">2.6340386931367608</Z_DOT>
        <X_DDOT units="km/s**2">-0.004146449401126482</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0045991315846719795</Y_DDOT>
        <Z_DDOT units="km/s**2">0.006153395852541846</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:06:32.000</EPOCH>
        <X units="km">3008.3316353150053</X>
        <Y units="km">3938.4272253974577</Y>
        <Z units="km">-4593.97653365602</Z>
        <X_DOT units="km/s">-3.4722477461026995</X_DOT>
        <Y_DOT units="km/s">6.160887188052846</Y_DOT>
        <Z_DOT units="km/s">2.9967971652102565</Z_DOT>
        <X_DDOT units="km/s**2">-0.003885756806196396</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005087128765042185</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005933878889416794</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:07:32.000</EPOCH>
        <X units="km">2793.1669958257435</X>
        <Y units="km">4298.641405582753</Y>
        <Z units="km">-4403.631885468617</Z>
        <X_DOT units="km/s">-3.697120150177446</X_DOT>
        <Y_DOT units="km/s">5.841610312387119</Y_DOT>
        <Z_DOT units="km/s">3.3455540767106515</Z_DOT>
        <X_DDOT units="km/s**2">-0.0036071033233864673</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005551276999655474</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005686861985976093</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:08:32.000</EPOCH>
        <X units="km">2565.0217806141113</X>
        <Y units="km">4638.8787869125135</Y>
        <Z units="km">-4192.822434588343</Z>
        <X_DOT units="km/s">-3.904767087245632</X_DOT>
        <Y_DOT units="km/s">5.495253796156648</Y_DOT>
        <Z_DOT units="km/s">3.6786939466358333</Z_DOT>
        <X_DDOT units="km/s**2">-0.0033117994696610633</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0059894369796113945</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005413516259471365</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:09:32.000</EPOCH>
        <X units="km">2324.9586676987747</X>
        <Y units="km">4957.562598073091</Y>
        <Z units="km">-3962.531838024527</Z>
        <X_DOT units="km/s">-4.09423075028905</X_DOT>
        <Y_DOT units="km/s">5.123438027514947</Y_DOT>
        <Z_DOT units="km/s">3.994675209224511</Z_DOT>
        <X_DDOT units="km/s**2">-0.003001231092557502</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006399593773150394</Y_DDOT>
        <Z_DDOT units="km/s**2">0.005115133409790598</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:10:32.000</EPOCH>
        <X units="km">2074.095266787254</X>
        <Y units="km">5253.216839207167</Y>
        <Z units="km">-3713.833852168501</Z>
        <X_DOT units="km/s">-4.264638576451894</X_DOT>
        <Y_DOT units="km/s">4.727900333258115</Y_DOT>
        <Z_DOT units="km/s">4.2920372593918925</Z_DOT>
        <X_DDOT units="km/s**2">-0.0026768526769760733</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006779865796882839</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004793119317234009</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:11:32.000</EPOCH>
        <X units="km">1813.5988852215219</X>
        <Y units="km">5524.473053125983</Y>
        <Z units="km">-3447.887273692667</Z>
        <X_DOT units="km/s">-4.415207157493585</X_DOT>
        <Y_DOT units="km/s">4.310486725682431</Y_DOT>
        <Z_DOT units="km/s">4.569407099142111</Z_DOT>
        <X_DDOT units="km/s**2">-0.002340180375867063</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007128513107986777</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004448987150271556</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:12:32.000</EPOCH>
        <X units="km">1544.6810719907987</X>
        <Y units="km">5770.076586828045</Y>
        <Z units="km">-3165.930494347813</Z>
        <X_DOT units="km/s">-4.545245724703597</X_DOT>
        <Y_DOT units="km/s">3.873143173042813</Y_DOT>
        <Z_DOT units="km/s">4.825505556706968</Z_DOT>
        <X_DDOT units="km/s**2">-0.0019927848010076843</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007443944987337629</Y_DDOT>
        <Z_DDOT units="km/s**2">0.004084350021879886</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:13:32.000</EPOCH>
        <X units="km">1268.591965753434</X>
        <Y units="km">5988.8923160332615</Y>
        <Z units="km">-2869.2756960835077</Z>
        <X_DOT units="km/s">-4.6541591949762084</X_DOT>
        <Y_DOT units="km/s">3.4179064369514363</Y_DOT>
        <Z_DOT units="km/s">5.059153052514892</Z_DOT>
        <X_DDOT units="km/s**2">-0.0016362836102983434</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007724726787739698</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0037009132342568636</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:14:32.000</EPOCH>
        <X units="km">986.6144735429845</X>
        <Y units="km">6179.909808085053</Y>
        <Z units="km">-2559.3027143987283</Z>
        <X_DOT units="km/s">-4.7414507669300585</X_DOT>
        <Y_DOT units="km/s">2.9468945214819815</Y_DOT>
        <Z_DOT units="km/s">5.26927488851</Z_DOT>
        <X_DDOT units="km/s**2">-0.0012723339280277387</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007969586025574795</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0033004661526294934</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:15:32.000</EPOCH>
        <X units="km">700.0583074343912</X>
        <Y units="km">6342.24790129597</Y>
        <Z units="km">-2237.452599164308</Z>
        <X_DOT units="km/s">-4.80672405814014</X_DOT>
        <Y_DOT units="km/s">2.4622967799228763</Y_DOT>
        <Z_DOT units="km/s">5.45490603980539</Z_DOT>
        <X_DDOT units="km/s**2">-9.026246343736943E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008177417698240968</Y_DDOT>
        <Z_DDOT units="km/s**2">0.002884873749517542</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:16:32.000</EPOCH>
        <X units="km">410.25390691762544</X>
        <Y units="km">6475.158681597984</Y>
        <Z units="km">-1905.22090334572</Z>
        <X_DOT units="km/s">-4.849684776715629</X_DOT>
        <Y_DOT units="km/s">1.9663637260627356</Y_DOT>
        <Z_DOT units="km/s">5.615195430149105</Z_DOT>
        <X_DDOT units="km/s**2">-5.288685600431084E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008347288813693034</Y_DDOT>
        <Z_DDOT units="km/s**2">0.00245606786121064</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:17:32.000</EPOCH>
        <X units="km">118.54627506688881</X>
        <Y units="km">6578.030840194337</Y>
        <Z units="km">-1564.150731089616</Z>
        <X_DOT units="km/s">-4.870141922596279</X_DOT>
        <Y_DOT units="km/s">1.4613965975961125</Y_DOT>
        <Z_DOT units="km/s">5.749409675193259</Z_DOT>
        <X_DDOT units="km/s**2">-1.5279462142609923E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008478442122197312</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0020160381983773327</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:18:32.000</EPOCH>
        <X units="km">-173.71124319077015</X>
        <Y units="km">6650.392398780126</Y>
        <Z units="km">-1215.825577524322</Z>
        <X_DOT units="km/s">-4.868008516042983</X_DOT>
        <Y_DOT units="km/s">0.949736719723338</Y_DOT>
        <Z_DOT units="km/s">5.856936280070608</Z_DOT>
        <X_DDOT units="km/s**2">2.2386006902873763E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008570299044052973</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0015668231526764008</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:19:32.000</EPOCH>
        <X units="km">-465.16321231574284</X>
        <Y units="km">6691.912791793009</Y>
        <Z units="km">-861.861993357077</Z>
        <X_DOT units="km/s">-4.843301852857468</X_DOT>
        <Y_DOT units="km/s">0.4337547172853362</Y_DOT>
        <Z_DOT units="km/s">5.937286280289618</Z_DOT>
        <X_DDOT units="km/s**2">5.993580833059868E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008622461790502455</Y_DDOT>
        <Z_DDOT units="km/s**2">0.0011105004409982066</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:20:32.000</EPOCH>
        <X units="km">-754.4583585447542</X>
        <Y units="km">6702.404298058401</Y>
        <Z units="km">-503.90210793688584</Z>
        <X_DOT units="km/s">-4.796143287874287</X_DOT>
        <Y_DOT units="km/s">-0.0841603761564854</Y_DOT>
        <Z_DOT units="km/s">5.990096317444648</Z_DOT>
        <X_DDOT units="km/s**2">9.71969516164374E-4</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008634714678338878</Y_DDOT>
        <Z_DDOT units="km/s**2">6.491776285577061E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:21:32.000</EPOCH>
        <X units="km">-1040.2557952199197</X>
        <Y units="km">6681.822817095532</Y>
        <Z units="km">-143.60604488768342</Z>
        <X_DOT units="km/s">-4.726757550220402</X_DOT>
        <Y_DOT units="km/s">-0.6016120640102197</Y_DOT>
        <Z_DOT units="km/s">6.015130143695545</Z_DOT>
        <X_DDOT units="km/s**2">0.0013399797492899441</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008607024641817682</Y_DDOT>
        <Z_DDOT units="km/s**2">1.8498257150726774E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:22:32.000</EPOCH>
        <X units="km">-1321.2311931166416</X>
        <Y units="km">6630.267988239553</Y>
        <Z units="km">217.3557352939954</Z>
        <X_DOT units="km/s">-4.635471595728607</X_DOT>
        <Y_DOT units="km/s">-1.1162073391335718</Y_DOT>
        <Z_DOT units="km/s">6.01227955139128</Z_DOT>
        <X_DDOT units="km/s**2">0.0017016971102708702</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008539540948389218</Y_DDOT>
        <Z_DDOT units="km/s**2">-2.799461809390832E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:23:32.000</EPOCH>
        <X units="km">-1596.0828682066344</X>
        <Y units="km">6547.982653600246</Y>
        <Z units="km">577.3101311357966</Z>
        <X_DOT units="km/s">-4.522713003718089</X_DOT>
        <Y_DOT units="km/s">-1.6255675955967326</Y_DOT>
        <Z_DOT units="km/s">5.981564726588828</Z_DOT>
        <X_DDOT units="km/s**2">0.0020554603964976605</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008432594127491443</Y_DDOT>
        <Z_DDOT units="km/s**2">-7.434689856547441E-4</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:24:32.000</EPOCH>
        <X units="km">-1863.537759778849</X>
        <Y units="km">6435.351668710195</Y>
        <Z units="km">934.5891000355712</Z>
        <X_DOT units="km/s">-4.389007927115205</X_DOT>
        <Y_DOT units="km/s">-2.127339452853089</Y_DOT>
        <Z_DOT units="km/s">5.92313402754606</Z_DOT>
        <X_DDOT units="km/s**2">0.002399646235222537</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008286694124183508</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0012034546676674383</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:25:32.000</EPOCH>
        <X units="km">-2122.3572724304736</X>
        <Y units="km">6292.900067505005</Y>
        <Z units="km">1287.5373276445735</Z>
        <X_DOT units="km/s">-4.234978606579193</X_DOT>
        <Y_DOT units="km/s">-2.61920544622148</Y_DOT>
        <Z_DOT units="km/s">5.837263191541294</Z_DOT>
        <X_DDOT units="km/s**2">0.0027326762521615255</X_DDOT>
        <Y_DDOT units="km/s**2">-0.008102527691769638</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0016577900077099762</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:26:32.000</EPOCH>
        <X units="km">-2371.3429561287467</X>
        <Y units="km">6121.290591017288</Y>
        <Z units="km">1634.519832643294</Z>
        <X_DOT units="km/s">-4.061340460919861</X_DOT>
        <Y_DOT units="km/s">-3.098894538499049</Y_DOT>
        <Z_DOT units="km/s">5.7243539755894535</Z_DOT>
        <X_DDOT units="km/s**2">0.003053024022181253</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00788095503977081</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0021043891187878957</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:27:32.000</EPOCH>
        <X units="km">-2609.3419993287775</X>
        <Y units="km">5921.3205918462</Y>
        <Z units="km">1973.9294731650114</Z>
        <X_DOT units="km/s">-3.86889876764692</X_DOT>
        <Y_DOT units="km/s">-3.5641924085682817</Y_DOT>
        <Z_DOT units="km/s">5.584932238782898</Z_DOT>
        <X_DDOT units="km/s**2">0.0033592217767712284</X_DDOT>
        <Y_DDOT units="km/s**2">-0.00762300575566192</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0025412026762962375</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:28:32.000</EPOCH>
        <X units="km">-2835.252511007877</X>
        <Y units="km">5693.918329078079</Y>
        <Z units="km">2304.194321649198</Z>
        <X_DOT units="km/s">-3.6585449489739146</X_DOT>
        <Y_DOT units="km/s">-4.012951474025482</Y_DOT>
        <Z_DOT units="km/s">5.419645476082545</Z_DOT>
        <X_DDOT units="km/s**2">0.0036498668441531184</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007329874020720009</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.002966226967235346</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:29:32.000</EPOCH>
        <X units="km">-3048.0285684386463</X>
        <Y units="km">5440.13867087461</Y>
        <Z units="km">2623.784875557281</Z>
        <X_DOT units="km/s">-3.4312524800146726</X_DOT>
        <Y_DOT units="km/s">-4.443100606132812</Y_DOT>
        <Z_DOT units="km/s">5.229259815421316</Z_DOT>
        <X_DDOT units="km/s**2">0.003923627799015612</X_DDOT>
        <Y_DDOT units="km/s**2">-0.007002913142142068</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003377512725101117</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:30:32.000</EPOCH>
        <X units="km">-3246.6850085686115</X>
        <Y units="km">5161.158224405562</Y>
        <Z units="km">2931.221072155226</Z>
        <X_DOT units="km/s">-3.1880724372568046</X_DOT>
        <Y_DOT units="km/s">-4.8526544967783956</Y_DOT>
        <Z_DOT units="km/s">5.01465649195633</Z_DOT>
        <X_DDOT units="km/s**2">0.004179250299985777</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006643629425304373</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003773173718053492</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:31:32.000</EPOCH>
        <X units="km">-3430.3019419974817</X>
        <Y units="km">4858.269915178528</Y>
        <Z units="km">3225.079076454597</Z>
        <X_DOT units="km/s">-2.9301287066773014</X_DOT>
        <Y_DOT units="km/s">-5.239722638609638</Y_DOT>
        <Z_DOT units="km/s">4.776827815219606</Z_DOT>
        <X_DDOT units="km/s**2">0.004415562594051936</X_DDOT>
        <Y_DDOT units="km/s**2">-0.006253675411669032</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004151395058990098</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:32:32.000</EPOCH>
        <X units="km">-3598.028969742253</X>
        <Y units="km">4532.877040100861</Y>
        <Z units="km">3503.9978124052623</Z>
        <X_DOT units="km/s">-2.658612872079189</X_DOT>
        <Y_DOT units="km/s">-5.602517881083593</Y_DOT>
        <Z_DOT units="km/s">4.516872646768497</Z_DOT>
        <X_DDOT units="km/s**2">0.004631480668242926</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005834842509412386</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004510441207170999</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:33:32.000</EPOCH>
        <X units="km">-3749.089084249517</X>
        <Y units="km">4186.486820795139</Y>
        <Z units="km">3766.68520854244</Z>
        <X_DOT units="km/s">-2.374778805377962</X_DOT>
        <Y_DOT units="km/s">-5.939364526847736</Y_DOT>
        <Z_DOT units="km/s">4.235991407728248</Z_DOT>
        <X_DDOT units="km/s**2">0.004826013029944735</X_DDOT>
        <Y_DDOT units="km/s**2">-0.005389053045372924</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004848663632052572</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:34:32.000</EPOCH>
        <X units="km">-3882.782237451228</X>
        <Y units="km">3820.7034857719664</Y>
        <Z units="km">4011.9241305069695</Z>
        <X_DOT units="km/s">-2.0799369816512474</X_DOT>
        <Y_DOT units="km/s">-6.24870593462581</Y_DOT>
        <Z_DOT units="km/s">3.9354806373490008</Z_DOT>
        <X_DDOT units="km/s**2">0.004998265098304961</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0049183517684066366</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005164508110999193</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:35:32.000</EPOCH>
        <X units="km">-3998.4885600597136</X>
        <Y units="km">3437.220912038743</Y>
        <Z units="km">4238.5779741750885</Z>
        <X_DOT units="km/s">-1.7754485427863456</X_DOT>
        <Y_DOT units="km/s">-6.529111596632477</Y_DOT>
        <Z_DOT units="km/s">3.616727125369332</Z_DOT>
        <X_DDOT units="km/s**2">0.005147443190243226</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0044248968357111455</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005456521633553619</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:36:32.000</EPOCH>
        <X units="km">-4095.671217757006</X>
        <Y units="km">3037.81485858353</Y>
        <Z units="km">4445.59589455037</Z>
        <X_DOT units="km/s">-1.4627191345167898</X_DOT>
        <Y_DOT units="km/s">-6.779283660478603</Y_DOT>
        <Z_DOT units="km/s">3.281201642586754</Z_DOT>
        <X_DDOT units="km/s**2">0.005272858085660721</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0039109503151463125</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005723358885969729</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:37:32.000</EPOCH>
        <X units="km">-4173.878891447955</X>
        <Y units="km">2624.3348259154923</Y>
        <Z units="km">4632.017647080954</Z>
        <X_DOT units="km/s">-1.1431925425310951</X_DOT>
        <Y_DOT units="km/s">-6.998062867554358</Y_DOT>
        <Z_DOT units="km/s">2.9304522955824632</Z_DOT>
        <X_DDOT units="km/s**2">0.005373928157532463</X_DDOT>
        <Y_DDOT units="km/s**2">-0.003378868238049876</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005963788290752325</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:38:32.000</EPOCH>
        <X units="km">-4232.747870312821</X>
        <Y units="km">2198.6955774607814</Y>
        <Z units="km">4796.97801966712</Z>
        <X_DOT units="km/s">-0.8183441541622332</X_DOT>
        <Y_DOT units="km/s">-7.184433881991956</Y_DOT>
        <Z_DOT units="km/s">2.5660975330307236</Z_DOT>
        <X_DDOT units="km/s**2">0.005450182053682322</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002831090238526732</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006176697577020127</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:39:32.000</EPOCH>
        <X units="km">-4272.003748008502</X>
        <Y units="km">1762.8683601015443</Y>
        <Z units="km">4939.710835312612</Z>
        <X_DOT units="km/s">-0.4896742729244629</X_DOT>
        <Y_DOT units="km/s">-7.337529986512892</Y_DOT>
        <Z_DOT units="km/s">2.1898188324416337</Z_DOT>
        <X_DDOT units="km/s**2">0.005501260918193372</X_DDOT>
        <Y_DDOT units="km/s**2">-0.002270128816686367</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006361098858621022</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:40:32.000</EPOCH>
        <X units="km">-4291.462714024658</X>
        <Y units="km">1318.871862498015</Y>
        <Z units="km">5059.552507145406</Z>
        <X_DOT units="km/s">-0.15870131385040429</X_DOT>
        <Y_DOT units="km/s">-7.456637123758888</Y_DOT>
        <Z_DOT units="km/s">1.803353097534586</Z_DOT>
        <X_DDOT units="km/s**2">0.005526920141605845</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0016985582648116212</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0065161331980976445</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:41:32.000</EPOCH>
        <X units="km">-4291.032433896804</X>
        <Y units="km">868.7629510483262</Y>
        <Z units="km">5155.945129383411</Z>
        <X_DOT units="km/s">0.1730450918039512</X_DOT>
        <Y_DOT units="km/s">-7.541197264089558</Y_DOT>
        <Z_DOT units="km/s">1.4084847977186201</Z_DOT>
        <X_DDOT units="km/s**2">0.005527030630312309</X_DDOT>
        <Y_DDOT units="km/s**2">-0.0011190032969674096</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0066410746358383285</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:42:32.000</EPOCH>
        <X units="km">-4270.7125137091</X>
        <Y units="km">414.62722440577255</Y>
        <Z units="km">5228.439089746377</Z>
        <X_DOT units="km/s">0.5040310533842068</X_DOT>
        <Y_DOT units="km/s">-7.590811083307045</Y_DOT>
        <Z_DOT units="km/s">1.0070378823547252</Z_DOT>
        <X_DDOT units="km/s**2">0.005501579586885724</X_DDOT>
        <Y_DDOT units="km/s**2">-5.341274240856715E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006735333665070802</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:43:32.000</EPOCH>
        <X units="km">-4230.594546079688</X>
        <Y units="km">-41.43057160894922</Y>
        <Z units="km">5276.695190809114</Z>
        <X_DOT units="km/s">0.8327254096347558</X_DOT>
        <Y_DOT units="km/s">-7.6052399363353205</Y_DOT>
        <Z_DOT units="km/s">0.6008675035953964</Z_DOT>
        <X_DDOT units="km/s**2">0.005450670794479887</X_DDOT>
        <Y_DDOT units="km/s**2">5.337888190603586E-5</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006798460134774151</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:44:32.000</EPOCH>
        <X units="km">-4170.861736606354</X>
        <Y units="km">-497.29622610552207</Y>
        <Z units="km">5300.48626985063</Z>
        <X_DOT units="km/s">1.1576067195442266</X_DOT>
        <Y_DOT units="km/s">-7.584407115541826</Y_DOT>
        <Z_DOT units="km/s">0.19185158262559465</Z_DOT>
        <X_DDOT units="km/s**2">0.005374524399933044</X_DDOT>
        <Y_DDOT units="km/s**2">6.408101898322409E-4</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00683014556411582</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:45:32.000</EPOCH>
        <X units="km">-4091.788111554461</X>
        <Y units="km">-950.8557990392179</Y>
        <Z units="km">5299.69830887157</Z>
        <X_DOT units="km/s">1.4771702250395</X_DOT>
        <Y_DOT units="km/s">-7.52839838513843</Y_DOT>
        <Z_DOT units="km/s">-0.2181177449354173</Z_DOT>
        <X_DDOT units="km/s**2">0.0052734761917914855</X_DDOT>
        <Y_DDOT units="km/s**2">0.0012254582303273904</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006830224853675159</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:46:32.000</EPOCH>
        <X units="km">-3993.737309386942</X>
        <Y units="km">-1400.0053673220837</Y>
        <Z units="km">5274.3310286234355</Z>
        <X_DOT units="km/s">1.7899347551518985</X_DOT>
        <Y_DOT units="km/s">-7.437461785936217</Y_DOT>
        <Z_DOT units="km/s">-0.6271427678807847</Z_DOT>
        <X_DDOT units="km/s**2">0.0051479763711569</X_DDOT>
        <Y_DDOT units="km/s**2">0.0018046240882010494</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006798677380506305</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:47:32.000</EPOCH>
        <X units="km">-3877.160960561331</X>
        <Y units="km">-1842.6607372526744</Y>
        <Z units="km">5224.497962710704</Z>
        <X_DOT units="km/s">2.0944495412067847</X_DOT>
        <Y_DOT units="km/s">-7.312006707650083</Y_DOT>
        <Z_DOT units="km/s">-1.0333288852015339</Z_DOT>
        <X_DDOT units="km/s**2">0.004998587815053617</X_DDOT>
        <Y_DDOT units="km/s**2">0.00237563041674066</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006735627466030518</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:48:32.000</EPOCH>
        <X units="km">-3742.596661845278</X>
        <Y units="km">-2276.767079307745</Y>
        <Z units="km">5150.426010084044</Z>
        <X_DOT units="km/s">2.389300912625723</X_DOT>
        <Y_DOT units="km/s">-7.152602228950145</Y_DOT>
        <Z_DOT units="km/s">-1.4347933009019491</Z_DOT>
        <X_DDOT units="km/s**2">0.004825983833912139</X_DDOT>
        <Y_DDOT units="km/s**2">0.0029358336233071686</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006641344207839663</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:49:32.000</EPOCH>
        <X units="km">-3590.665553222561</X>
        <Y units="km">-2700.3084414433283</Y>
        <Z units="km">5052.454466532247</Z>
        <X_DOT units="km/s">2.6731188430859762</X_DOT>
        <Y_DOT units="km/s">-6.959974728531004</Y_DOT>
        <Z_DOT units="km/s">-1.829673689467835</Z_DOT>
        <X_DDOT units="km/s**2">0.004630945426773098</X_DDOT>
        <Y_DDOT units="km/s**2">0.0034826359744242305</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006516240668743943</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:50:32.000</EPOCH>
        <X units="km">-3422.069507269002</X>
        <Y units="km">-3111.3170973430947</Y>
        <Z units="km">4931.033538093419</Z>
        <X_DOT units="km/s">2.944583317061556</X_DOT>
        <Y_DOT units="km/s">-6.735004773608626</Y_DOT>
        <Z_DOT units="km/s">-2.216136793282641</Z_DOT>
        <X_DDOT units="km/s**2">0.004414358039929108</X_DDOT>
        <Y_DDOT units="km/s**2">0.004013497567554155</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006360872418811357</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:51:32.000</EPOCH>
        <X units="km">-3237.5879426650463</X>
        <Y units="km">-3507.882686531009</Y>
        <Z units="km">4786.722341634808</Z>
        <X_DOT units="km/s">3.2024304871782467</X_DOT>
        <Y_DOT units="km/s">-6.478723295449506</Y_DOT>
        <Z_DOT units="km/s">-2.592386913106756</Z_DOT>
        <X_DDOT units="km/s**2">0.004177207836936207</X_DDOT>
        <Y_DDOT units="km/s**2">0.004525948115919997</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.006175935428723953</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:52:32.000</EPOCH>
        <X units="km">-3038.0742752695865</X>
        <Y units="km">-3888.1611039400173</Y>
        <Z units="km">4620.186400184631</Z>
        <X_DOT units="km/s">3.445458593360724</X_DOT>
        <Y_DOT units="km/s">-6.192307064774345</Y_DOT>
        <Z_DOT units="km/s">-2.9566742527175167</Z_DOT>
        <X_DDOT units="km/s**2">0.003920577490232732</X_DDOT>
        <Y_DDOT units="km/s**2">0.005017598492108295</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005962263315512887</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:53:32.000</EPOCH>
        <X units="km">-2824.452021901695</X>
        <Y units="km">-4250.383097395505</Y>
        <Z units="km">4432.194642930269</Z>
        <X_DOT units="km/s">3.672533615434447</X_DOT>
        <Y_DOT units="km/s">-5.877073483148186</Y_DOT>
        <Z_DOT units="km/s">-3.3073030789558047</Z_DOT>
        <X_DDOT units="km/s**2">0.0036456415069936123</X_DDOT>
        <Y_DDOT units="km/s**2">0.005486151975793215</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00572082394462557</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:54:32.000</EPOCH>
        <X units="km">-2597.710573652513</X>
        <Y units="km">-4592.862532538515</Y>
        <Z units="km">4223.615922113217</Z>
        <X_DOT units="km/s">3.882594631676844</X_DOT>
        <Y_DOT units="km/s">-5.534474709753219</Y_DOT>
        <Z_DOT units="km/s">-3.6426396587535765</Z_DOT>
        <X_DDOT units="km/s**2">0.0033536611043063574</X_DDOT>
        <Y_DDOT units="km/s**2">0.005929415150796857</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005452715395312114</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:55:32.000</EPOCH>
        <X units="km">-2358.9006571713585</X>
        <Y units="km">-4914.004285975727</Y>
        <Z units="km">3995.4150613422585</Z>
        <X_DOT units="km/s">4.0746588567923965</X_DOT>
        <Y_DOT units="km/s">-5.166091146224164</Y_DOT>
        <Z_DOT units="km/s">-3.961119935229952</Z_DOT>
        <X_DDOT units="km/s**2">0.0030459786512678595</X_DDOT>
        <Y_DDOT units="km/s**2">0.006345308396865441</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.005159161299482617</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:56:32.000</EPOCH>
        <X units="km">-2109.129503928643</X>
        <Y units="km">-5212.311728901753</Y>
        <Z units="km">3748.6484521012053</Z>
        <X_DOT units="km/s">4.24782633391832</X_DOT>
        <Y_DOT units="km/s">-4.773624305490988</Y_DOT>
        <Z_DOT units="km/s">-4.261256905650044</Z_DOT>
        <X_DDOT units="km/s**2">0.0027240116981494334</X_DDOT>
        <Y_DDOT units="km/s**2">0.006731875922025053</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004841505567464162</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:57:32.000</EPOCH>
        <X units="km">-1849.55574894351</X>
        <Y units="km">-5486.393765093677</Y>
        <Z units="km">3484.459217433096</Z>
        <X_DOT units="km/s">4.401284256553658</X_DOT>
        <Y_DOT units="km/s">-4.358889093797947</Y_DOT>
        <Z_DOT units="km/s">-4.5416476649478135</Z_DOT>
        <X_DDOT units="km/s**2">0.002389246615339715</X_DDOT>
        <Y_DDOT units="km/s**2">0.007087295282209602</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.00450120651745522</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:58:32.000</EPOCH>
        <X units="km">-1581.384081868768</X>
        <Y units="km">-5734.971389022384</Y>
        <Z units="km">3204.0719639291356</Z>
        <X_DOT units="km/s">4.534310897743438</X_DOT>
        <Y_DOT units="km/s">-3.9238055382335757</Y_DOT>
        <Z_DOT units="km/s">-4.800980079624119</Z_DOT>
        <X_DDOT units="km/s**2">0.002043231867330321</X_DDOT>
        <Y_DDOT units="km/s**2">0.007409886336044822</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.004139830428913432</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T07:59:32.000</EPOCH>
        <X units="km">-1305.8596746379908</X>
        <Y units="km">-5956.883731859095</Y>
        <Z units="km">2908.7871452226036</Z>
        <X_DOT units="km/s">4.646279125441801</X_DOT>
        <Y_DOT units="km/s">-3.4703899951866233</Y_DOT>
        <Z_DOT units="km/s">-5.038039058150396</Z_DOT>
        <X_DDOT units="km/s**2">0.001687570949529596</X_DDOT>
        <Y_DDOT units="km/s**2">0.007698119584248321</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.0037590445435904908</Z_DDOT>
      </stateVector>
      <stateVector>
        <EPOCH>2007-11-20T08:00:32.000</EPOCH>
        <X units="km">-1024.262411093671</X>
        <Y units="km">-6151.093565369357</Y>
        <Z units="km">2599.975062176349</Z>
        <X_DOT units="km/s">4.736659484718843</X_DOT>
        <Y_DOT units="km/s">-3.00074587811972</Y_DOT>
        <Z_DOT units="km/s">-5.2517123855350265</Z_DOT>
        <X_DDOT units="km/s**2">0.0013239150181527405</X_DDOT>
        <Y_DDOT units="km/s**2">0.007950623845074827</Y_DDOT>
        <Z_DDOT units="km/s**2">-0.003360609541418661</Z_DDOT>
      </stateVector>
    </data>
  </body>
</oem>
