within;
package P
  model E "Also in E.mo"
  end E;
end P;
